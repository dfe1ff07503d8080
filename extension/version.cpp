// The version string the executable prints (`vecsym --version`).
#include "version.h"

namespace vecsym {
const char* version_string() { return "vecsym " VECSYM_VERSION; }
}  // namespace vecsym
