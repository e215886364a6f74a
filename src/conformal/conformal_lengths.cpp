// Discrete conformal scaling of edge lengths.
#include "ricciquad/conformal/conformal_lengths.h"

#include <cmath>

namespace rq {

EdgeData<double> conformal_lengths(const Mesh& mesh, const EdgeData<double>& lengths0, const Eigen::VectorXd& u) {
  EdgeData<double> l(static_cast<std::size_t>(mesh.nEdges()));
  for (int e = 0; e < mesh.nEdges(); ++e) {
    const Halfedge h = mesh.halfedge(Edge{e});
    l[e] = std::exp(0.5 * (u[mesh.tail(h).idx] + u[mesh.head(h).idx])) * lengths0[e];
  }
  return l;
}

}  // namespace rq
