// A stand-in media module from "another build": the right entry, another build id, no factories.
// media_module_test.cpp loads it and expects a refusal before any factory could be called.
#include "render/media_module.h"

extern "C" __attribute__((visibility("default"))) const battswarm::MediaModule* battswarm_media_module() {
  static const battswarm::MediaModule module{"another-build", nullptr, nullptr, nullptr};
  return &module;
}
