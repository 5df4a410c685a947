// The media module's one export (render/media_module.h): its build id and factories. Asking for
// them also silences FFmpeg's own log once for the process: each failure is one line of ours.
#include "render/media_module.h"

extern "C" {
#include <libavutil/log.h>
}

extern "C" __attribute__((visibility("default"))) const battswarm::MediaModule* battswarm_media_module() {
  static const battswarm::MediaModule module = [] {
    av_log_set_level(AV_LOG_QUIET);
    return battswarm::MediaModule{BATTSWARM_MEDIA_BUILD_ID, battswarm::osmesa_make_renderer, battswarm::av_make_encoder,
                                  battswarm::av_probe_video};
  }();
  return &module;
}
