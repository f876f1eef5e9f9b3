#include "typeset/tex_tree.h"

namespace crashspeed::typeset {

AtomClass atomClassOf(const TexTree& tree, int node) {
    const Node& n = tree.node(node);
    switch (n.kind) {
    case NodeKind::symbol: return n.atom;
    case NodeKind::function: return AtomClass::op;
    case NodeKind::fraction:
    case NodeKind::fenced: return AtomClass::inner;
    case NodeKind::scripts: return atomClassOf(tree, n.children[0]);
    case NodeKind::sequence:
    case NodeKind::text:
    case NodeKind::radical:
    case NodeKind::space: return AtomClass::ord;
    }
    return AtomClass::ord;
}

std::vector<AtomClass> listClasses(const TexTree& tree, int sequence) {
    const std::vector<int>& atoms = tree.node(sequence).children;
    std::vector<AtomClass> classes(atoms.size(), AtomClass::ord);
    int previous = -1;  // the last atom that is not glue
    for (std::size_t i = 0; i < atoms.size(); ++i) {
        if (tree.node(atoms[i]).kind == NodeKind::space) {
            continue;
        }
        AtomClass current = atomClassOf(tree, atoms[i]);
        AtomClass* before = previous < 0 ? nullptr : &classes[static_cast<std::size_t>(previous)];
        if (current == AtomClass::bin &&
            (before == nullptr || *before == AtomClass::bin || *before == AtomClass::op || *before == AtomClass::rel ||
             *before == AtomClass::open || *before == AtomClass::punct)) {
            current = AtomClass::ord;  // rule 5
        }
        if (before != nullptr && *before == AtomClass::bin &&
            (current == AtomClass::rel || current == AtomClass::close || current == AtomClass::punct)) {
            *before = AtomClass::ord;  // rule 6
        }
        classes[i] = current;
        previous = static_cast<int>(i);
    }
    if (previous >= 0 && classes[static_cast<std::size_t>(previous)] == AtomClass::bin) {
        classes[static_cast<std::size_t>(previous)] = AtomClass::ord;
    }
    return classes;
}

} // namespace crashspeed::typeset
