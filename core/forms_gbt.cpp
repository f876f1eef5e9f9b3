#include "registry.h"
namespace crashspeed {
std::vector<FormSpec> gbtForms() { return {}; }
}
