#include "annex_b.h"
