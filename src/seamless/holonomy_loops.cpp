// Tree–cotree basis of handle loops and boundary-to-boundary dual paths (docs/design.md §7).
#include "ricciquad/seamless/holonomy_loops.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <stdexcept>
#include <queue>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/disjoint_sets.h"

namespace rq {
namespace {

/// Breadth-first spanning tree of the dual graph (faces joined across interior edges).
struct DualTree {
  std::vector<Halfedge> to_parent;   // per face: its halfedge on the edge toward the parent
  std::vector<int> depth;
  std::vector<char> edge_in_tree;    // per edge
};

DualTree dual_tree(const Mesh& mesh, Face root) {
  DualTree t;
  t.to_parent.assign(mesh.nFaces(), Halfedge{-1});
  t.depth.assign(mesh.nFaces(), -1);
  t.edge_in_tree.assign(mesh.nEdges(), 0);
  std::queue<int> queue;
  t.depth[root.idx] = 0;
  queue.push(root.idx);
  int reached = 1;
  while (!queue.empty()) {
    const int f = queue.front();
    queue.pop();
    for (int k = 0; k < 3; ++k) {
      const Halfedge h{3 * f + k};
      const Halfedge o = mesh.twin(h);
      if (mesh.isBoundary(o)) continue;
      const int g = mesh.face(o).idx;
      if (t.depth[g] >= 0) continue;
      t.depth[g] = t.depth[f] + 1;
      t.to_parent[g] = o;
      t.edge_in_tree[mesh.edge(h).idx] = 1;
      queue.push(g);
      ++reached;
    }
  }
  if (reached != mesh.nFaces())
    throw InputError("seamless: the mesh is not connected (face " + std::to_string(root.idx) + " reaches " +
                     std::to_string(reached) + " of " + std::to_string(mesh.nFaces()) +
                     " faces); split it into components and process each one separately");
  return t;
}

int find_root(std::vector<int>& parent, int v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

/// Edges left over by a primal spanning tree of the edges outside the dual tree, where the tree
/// takes every boundary edge but the first of each loop: one per handle (2g in all).
std::vector<Edge> handle_edges(const Mesh& mesh, const DualTree& tree) {
  std::vector<int> parent(mesh.nVertices());
  std::iota(parent.begin(), parent.end(), 0);
  auto join = [&](Halfedge h) {
    const int a = find_root(parent, mesh.tail(h).idx), b = find_root(parent, mesh.head(h).idx);
    if (a == b) return false;
    parent[a] = b;
    return true;
  };
  for (int i = 0; i < static_cast<int>(mesh.boundaryLoops().size()); ++i) {
    const std::vector<Halfedge> loop = mesh.boundaryLoop(i);
    for (std::size_t k = 1; k < loop.size(); ++k) join(loop[k]);
  }
  std::vector<Edge> leftover;
  for (int e = 0; e < mesh.nEdges(); ++e) {
    if (tree.edge_in_tree[e] || mesh.isBoundary(Edge{e})) continue;
    if (!join(mesh.halfedge(Edge{e}))) leftover.push_back(Edge{e});
  }
  return leftover;
}

Face parent_face(const Mesh& mesh, const DualTree& tree, Face f) { return mesh.face(mesh.twin(tree.to_parent[f.idx])); }

/// Faces from `from` up to (excluding) the ancestor at depth `stop_depth`, with the halfedge
/// each leaves through.
std::vector<Halfedge> climb(const Mesh& mesh, const DualTree& tree, Face from, int stop_depth) {
  std::vector<Halfedge> exits;
  for (Face f = from; tree.depth[f.idx] > stop_depth; f = parent_face(mesh, tree, f))
    exits.push_back(tree.to_parent[f.idx]);
  return exits;
}

/// The exits of the tree path from face a to face b, in order (a ≠ b or empty).
std::vector<Halfedge> tree_path(const Mesh& mesh, const DualTree& tree, Face a, Face b) {
  Face x = a, y = b;
  while (tree.depth[x.idx] > tree.depth[y.idx]) x = parent_face(mesh, tree, x);
  while (tree.depth[y.idx] > tree.depth[x.idx]) y = parent_face(mesh, tree, y);
  while (x.idx != y.idx) {
    x = parent_face(mesh, tree, x);
    y = parent_face(mesh, tree, y);
  }
  const int lca_depth = tree.depth[x.idx];
  std::vector<Halfedge> exits = climb(mesh, tree, a, lca_depth);
  const std::vector<Halfedge> down = climb(mesh, tree, b, lca_depth);
  for (auto it = down.rbegin(); it != down.rend(); ++it) exits.push_back(mesh.twin(*it));
  return exits;
}

/// Strip steps from an entry halfedge and the successive exits (each exit's twin enters the next).
std::vector<HolonomyLoop::Step> strip_from(const Mesh& mesh, Halfedge enter, const std::vector<Halfedge>& exits) {
  std::vector<HolonomyLoop::Step> strip;
  for (const Halfedge leave : exits) {
    strip.push_back({enter, leave});
    enter = mesh.twin(leave);
  }
  return strip;
}

/// Signed corner angles of a strip: leaving through next(enter) turns right around the shared
/// vertex (−angle there), leaving through prev(enter) turns left (+angle).
std::vector<SignedCorner> strip_terms(const Mesh& mesh, const std::vector<HolonomyLoop::Step>& strip) {
  std::vector<SignedCorner> terms;
  for (const HolonomyLoop::Step& s : strip) {
    if (s.leave == mesh.next(s.enter)) terms.push_back({mesh.corner(s.leave), -1});
    else terms.push_back({mesh.corner(s.enter), +1});
  }
  return terms;
}

/// What one alignment path ends on: a boundary loop, or a feature edge (feature curves on no loop).
struct AlignmentTarget {
  int boundary_loop = -1;
  int feature_edge = -1;
};

/// Whether neither face of feature edge e has another feature or boundary edge: there a field
/// aligned with the features is aligned with e on both sides, so a path ending across e measures
/// its rotation against e itself (field_loop_rotations).
bool clean_feature_edge(const Mesh& mesh, const EdgeData<char>& feature, int e) {
  const Halfedge h = mesh.halfedge(Edge{e});
  for (const Halfedge side : {h, mesh.twin(h)})
    for (const Halfedge other : {mesh.next(side), mesh.prev(side)})
      if (feature[mesh.edge(other)] || mesh.isBoundary(mesh.edge(other))) return false;
  return true;
}

/// Boundary loops and feature curves (edges joined at shared vertices) joined into groups where
/// they share a vertex; the targets of every group but the reference one (that of loop 0, else of
/// the first feature edge): its first loop, or its first clean feature edge (else its first). On
/// a surface without boundary, `reference` gets the reference group's edge the paths start from.
std::vector<AlignmentTarget> alignment_targets(const Mesh& mesh, const EdgeData<char>& feature, int& reference) {
  const int loops = static_cast<int>(mesh.boundaryLoops().size());
  DisjointSets sets(mesh.nVertices());
  for (int i = 0; i < loops; ++i)
    for (const Halfedge h : mesh.boundaryLoop(i)) sets.unite(mesh.tail(h).idx, mesh.head(h).idx);
  std::vector<int> features;
  for (int e = 0; e < static_cast<int>(feature.size()); ++e)
    if (feature[e]) {
      features.push_back(e);
      const Halfedge h = mesh.halfedge(Edge{e});
      sets.unite(mesh.tail(h).idx, mesh.head(h).idx);
    }
  const auto group_of_loop = [&](int i) { return sets.find(mesh.tail(mesh.boundaryLoops()[static_cast<std::size_t>(i)]).idx); };
  const auto group_of_edge = [&](int e) { return sets.find(mesh.tail(mesh.halfedge(Edge{e})).idx); };
  std::map<int, int> target_edge;   // per group: its first clean feature edge, else its first
  for (int e : features) {
    const auto [it, fresh] = target_edge.emplace(group_of_edge(e), e);
    if (!fresh && !clean_feature_edge(mesh, feature, it->second) && clean_feature_edge(mesh, feature, e)) it->second = e;
  }
  std::vector<char> seen(static_cast<std::size_t>(mesh.nVertices()), 0);
  const auto first_of_group = [&](int group) {
    if (seen[static_cast<std::size_t>(group)]) return false;
    seen[static_cast<std::size_t>(group)] = 1;
    return true;
  };
  std::vector<AlignmentTarget> targets;
  reference = -1;
  if (loops > 0) {
    first_of_group(group_of_loop(0));
  } else if (!features.empty()) {
    first_of_group(group_of_edge(features.front()));
    reference = target_edge[group_of_edge(features.front())];
  }
  for (int i = 1; i < loops; ++i)
    if (first_of_group(group_of_loop(i))) targets.push_back({i, -1});
  for (int e : features)
    if (first_of_group(group_of_edge(e))) targets.push_back({-1, target_edge[group_of_edge(e)]});
  return targets;
}

}  // namespace

std::vector<HolonomyLoop> holonomy_loops(const Mesh& mesh, const EdgeData<char>& feature) {
  if (mesh.nFaces() == 0) throw InputError("seamless: the mesh has no faces; give a triangle mesh");
  if (!feature.raw().empty() && static_cast<int>(feature.size()) != mesh.nEdges())
    throw std::logic_error("internal error: seamless: " + std::to_string(feature.size()) + " feature flags for " +
                           std::to_string(mesh.nEdges()) + " edges");
  const std::vector<Halfedge>& loops = mesh.boundaryLoops();
  // Without boundary the paths start across the reference feature edge, from its face.
  int reference_feature = -1;
  const std::vector<AlignmentTarget> targets = alignment_targets(mesh, feature, reference_feature);
  const Halfedge start = !loops.empty()           ? mesh.twin(loops[0])
                         : reference_feature >= 0 ? mesh.halfedge(Edge{reference_feature})
                                                  : Halfedge{0};
  const Face root = mesh.face(start);
  const DualTree tree = dual_tree(mesh, root);
  std::vector<HolonomyLoop> result;
  for (const Edge e : handle_edges(mesh, tree)) {
    const Halfedge h = mesh.halfedge(e), o = mesh.twin(h);
    std::vector<Halfedge> exits = tree_path(mesh, tree, mesh.face(h), mesh.face(o));
    exits.push_back(o);   // back across e into face(h)
    HolonomyLoop loop;
    loop.kind = HolonomyLoop::Kind::Handle;
    loop.strip = strip_from(mesh, h, exits);
    loop.terms = strip_terms(mesh, loop.strip);
    result.push_back(std::move(loop));
  }
  for (const AlignmentTarget& target : targets) {
    HolonomyLoop loop;
    Halfedge end;
    if (target.boundary_loop >= 0) {
      end = mesh.twin(loops[static_cast<std::size_t>(target.boundary_loop)]);
      loop.kind = HolonomyLoop::Kind::BoundaryPath;
      loop.boundary_loop = target.boundary_loop;
    } else {
      end = mesh.halfedge(Edge{target.feature_edge});
      loop.kind = HolonomyLoop::Kind::FeaturePath;
    }
    std::vector<Halfedge> exits = tree_path(mesh, tree, root, mesh.face(end));
    // Out through the boundary loop or across the feature edge, unless the tree path reached
    // face(end) across that very edge (then it has crossed it already).
    if (exits.empty() || exits.back() != mesh.twin(end)) exits.push_back(end);
    Halfedge enter = start;
    if (exits.front() == start) {   // the path leaves the root back across the start feature edge
      enter = mesh.twin(start);
      exits.erase(exits.begin());
    }
    loop.strip = strip_from(mesh, enter, exits);
    loop.terms = strip_terms(mesh, loop.strip);
    result.push_back(std::move(loop));
  }
  return result;
}

namespace {

/// A strip step by face and crossed edges, which a flip keeps (halfedge slots it moves).
struct EdgeStep {
  int face, enter, leave;
};

/// The halfedge of face f on edge e.
Halfedge face_halfedge(const Mesh& mesh, int f, int e) {
  for (int k = 0; k < 3; ++k)
    if (mesh.edge(Halfedge{3 * f + k}).idx == e) return Halfedge{3 * f + k};
  throw std::logic_error("internal error: seamless: a transported loop leaves face " + std::to_string(f) +
                         " through an edge it does not have");
}

/// The steps of one strip after flipping edge e between faces a and b; new face a holds the
/// sides in_a, new face b the others.
std::vector<EdgeStep> rerouted(std::vector<EdgeStep> steps, bool closed, int a, int b, int e, const int in_a[2]) {
  auto in_quad = [&](const EdgeStep& s) { return s.face == a || s.face == b; };
  if (closed) {   // start outside the quadrilateral so no run wraps around the end
    const auto outside = std::find_if_not(steps.begin(), steps.end(), in_quad);
    if (outside == steps.end()) return steps;
    std::rotate(steps.begin(), outside, steps.end());
  }
  std::vector<EdgeStep> out;
  for (std::size_t i = 0; i < steps.size();) {
    if (!in_quad(steps[i])) {
      out.push_back(steps[i++]);
      continue;
    }
    const int enter = steps[i].enter;
    while (i + 1 < steps.size() && in_quad(steps[i + 1])) ++i;
    const int leave = steps[i++].leave;
    const bool enter_a = enter == in_a[0] || enter == in_a[1], leave_a = leave == in_a[0] || leave == in_a[1];
    if (enter_a == leave_a) {
      out.push_back({enter_a ? a : b, enter, leave});
    } else {
      out.push_back({enter_a ? a : b, enter, e});
      out.push_back({enter_a ? b : a, e, leave});
    }
  }
  return out;
}

}  // namespace

void transport_loops(Mesh& mesh, const FlipHistory& history, std::size_t first, std::vector<HolonomyLoop>& loops) {
  for (std::size_t r = first; r < history.flips.size(); ++r) {
    const FlipRecord& flip = history.flips[r];
    const Halfedge h{3 * flip.face_a + flip.slot_a};
    const Halfedge t = mesh.twin(h);
    const int e = mesh.edge(h).idx;
    // New face a is (k, l, j): sides l–j and j–k; new face b is (l, k, i).
    const int in_a[2] = {mesh.edge(mesh.prev(t)).idx, mesh.edge(mesh.next(h)).idx};
    std::vector<std::vector<EdgeStep>> steps(loops.size());
    for (std::size_t i = 0; i < loops.size(); ++i)
      for (const HolonomyLoop::Step& s : loops[i].strip)
        steps[i].push_back({mesh.face(s.enter).idx, mesh.edge(s.enter).idx, mesh.edge(s.leave).idx});
    if (!mesh.flip(Edge{e})) throw std::logic_error("internal error: seamless: a recorded flip cannot be replayed");
    for (std::size_t i = 0; i < loops.size(); ++i) {
      const bool closed = loops[i].kind == HolonomyLoop::Kind::Handle;
      loops[i].strip.clear();
      for (const EdgeStep& s : rerouted(std::move(steps[i]), closed, flip.face_a, flip.face_b, e, in_a))
        loops[i].strip.push_back({face_halfedge(mesh, s.face, s.enter), face_halfedge(mesh, s.face, s.leave)});
    }
  }
  for (HolonomyLoop& loop : loops) loop.terms = strip_terms(mesh, loop.strip);
}

double loop_rotation(const HolonomyLoop& loop, const CornerData<double>& angles) {
  double sum = 0;
  for (const SignedCorner& t : loop.terms) sum += t.sign * angles[t.corner];
  return sum;
}

}  // namespace rq
