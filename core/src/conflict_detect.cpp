#include "conflict_detect.hpp"

namespace weecbs {

void detect_conflicts(const PathTable& table, int a, PathRef p, bool tr, std::vector<Conflict>& out) {
  const int cost_a = p.cost();
  table.for_each_conflict(a, p, [&](int b, RawConflict kind, int cell, int cell2, int t) {
    Conflict c;
    c.cell1 = cell;
    c.t = t;
    c.a1 = a;
    c.a2 = b;
    switch (kind) {
      case RawConflict::Vertex:
        if (tr && t == cost_a)
          c.type = ConflictType::Target;  // a arrives here for good
        else if (tr && t == table.path(b).cost())
          c.type = ConflictType::Target, c.a1 = b, c.a2 = a;
        else
          c.type = ConflictType::Vertex;
        break;
      case RawConflict::Edge:
        c.type = ConflictType::Edge;
        c.cell2 = cell2;
        break;
      case RawConflict::OtherParked:  // a passes b's goal after b arrived
        c.type = tr ? ConflictType::Target : ConflictType::Vertex;
        if (tr) c.a1 = b, c.a2 = a;
        break;
      case RawConflict::SelfParked:  // b passes a's goal after a arrived
        c.type = tr ? ConflictType::Target : ConflictType::Vertex;
        break;
    }
    out.push_back(c);
  });
}

}  // namespace weecbs
