#include "gbt.h"
