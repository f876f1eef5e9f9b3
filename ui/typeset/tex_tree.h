// The formula as a tree of nodes, parsed from the LaTeX subset the core
// writes (tex_parser.h). Nodes live in one vector and refer to their children
// by index; a layout's boxes name the node they show by the same index.
#pragma once

#include <QString>

#include <optional>
#include <vector>

namespace crashspeed::typeset {

// TeX's classes of atoms (The TeXbook, ch. 17): the space between two
// neighbours depends on their classes (math_style.h, spaceBetween).
enum class AtomClass { ord, op, bin, rel, open, close, punct, inner };

enum class NodeKind {
    sequence,  // atoms side by side: the formula, a {group}, an argument, \mathrm{..}
    symbol,    // characters drawn as one run: a letter, a number, an operator, a bracket
    function,  // \sin, \operatorname{..}: an upright name, spaced as an operator
    text,      // \text{..}: upright text in the text font, spaces kept
    space,     // \, or \quad
    fraction,  // children: numerator, denominator
    radical,   // children: argument
    fenced,    // \left..\right: children: content; text: the left and the right delimiter
    scripts,   // children: base, subscript or -1, superscript or -1
};

struct Node {
    NodeKind kind = NodeKind::sequence;
    AtomClass atom = AtomClass::ord;  // symbol: its class; the others have theirs by kind
    QString text;                     // symbol, function, text: what is drawn
    bool italic = false;              // symbol: a math letter (Latin, lowercase Greek)
    int spaceMu = 0;                  // space: its width in mu (1/18 em)
    int position = 0;                 // where in the LaTeX the node starts
    std::vector<int> children;
};

struct TexTree {
    std::vector<Node> nodes;
    int root = -1;  // a sequence
    const Node& node(int index) const { return nodes[static_cast<std::size_t>(index)]; }
};

struct ParseError {
    int position = 0;  // in UTF-16 code units of the LaTeX
    QString message;   // English, for developers and logs
};

struct ParseResult {
    TexTree tree;
    std::optional<ParseError> error;  // set: the tree is empty
    bool ok() const { return !error.has_value(); }
};

// A node's class as its neighbours see it: a fraction and \left..\right are
// inner atoms, a function an operator, a script the class of its base
// (The TeXbook, Appendix G, rules 15e, 19 and 17).
AtomClass atomClassOf(const TexTree& tree, int node);

// The classes of the atoms of a sequence node, by Appendix G's rules 5 and
// 6: a binary operator first in the list, after an operator, a relation, an
// opening bracket or punctuation, or before a relation, a closing bracket,
// punctuation or the end is ordinary (a unary minus). Glue (\, \quad) is
// not an atom: it stands between atoms without separating them (its class
// reads ord and is not looked at).
std::vector<AtomClass> listClasses(const TexTree& tree, int sequence);

} // namespace crashspeed::typeset
