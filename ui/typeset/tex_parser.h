// Parses the LaTeX subset the core writes for its formulas into a TexTree:
// \frac, \sqrt, _ and ^, \left( \right) and [ ] |, \cdot \times \pm \mp \le
// \ge \approx, \, and \quad, \mathrm, \text, \operatorname, the functions
// \sin..\max, a set of Greek letters, digits, Latin letters, + - = < > , ; /
// ( ) [ ], the full-width tilde ～ of a Chinese range and {groups}. Anything
// else is a ParseError (position and message); the parser never throws out
// and bounds its input and nesting.
#pragma once

#include "typeset/tex_tree.h"

namespace crashspeed::typeset {

inline constexpr int kMaxTexLength = 20000;
inline constexpr int kMaxTexNesting = 40;

ParseResult parseTex(const QString& tex);

} // namespace crashspeed::typeset
