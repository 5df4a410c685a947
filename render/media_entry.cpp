// The media module's one export (render/media_module.h): its build id and factories.
#include "render/media_module.h"

extern "C" __attribute__((visibility("default"))) const battswarm::MediaModule* battswarm_media_module() {
  static const battswarm::MediaModule module{BATTSWARM_MEDIA_BUILD_ID, battswarm::osmesa_make_renderer,
                                             battswarm::av_make_encoder, battswarm::av_probe_video};
  return &module;
}
