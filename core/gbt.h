// GB/T 33195-2016 Table A.1 rows (placeholder, being written).
#pragma once
namespace crashspeed::gbt {}
