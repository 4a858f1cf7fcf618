// Placeholders for commands whose modules are being built; each is replaced
// by its own cmd_<name>.cc.
#include "apps/commands.h"

namespace ka::apps {
}  // namespace ka::apps
