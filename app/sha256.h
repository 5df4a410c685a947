// SHA-256 moved to sim/ (the config loader hashes method plugins); kept so app/ includes stay.
#pragma once
#include "sim/sha256.h"
