// A formula as one line of Unicode text, for accessible names, tooltips and
// "Copy as text": scripts as Unicode sub- and superscripts where every
// character has one (x₁₀, v²), else after _ or ^ (v_P0, in parentheses when
// longer than one word); fractions as a/b, each part in parentheses unless
// it is a single atom ((a + b)/2); radicals as √, the same way (√(2gh)).
#pragma once

#include "typeset/tex_tree.h"

namespace crashspeed::typeset {

QString plainText(const TexTree& tree);
// The LaTeX itself when it does not parse.
QString texToPlainText(const QString& tex);

} // namespace crashspeed::typeset
