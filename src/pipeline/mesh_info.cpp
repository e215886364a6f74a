// `ricciquad info`: findings and topology of an input, as JSON and as text.
#include "ricciquad/pipeline/mesh_info.h"

#include <sstream>

#include "json_support.h"
#include "ricciquad/io/read_cad.h"
#include "ricciquad/io/read_mesh.h"
#include "ricciquad/mesh/mesh.h"
#include "ricciquad/pipeline/load_input.h"

namespace rq {
namespace {

const char* severity_name(Finding::Severity s) { return s == Finding::Severity::Error ? "error" : "warning"; }

}  // namespace

MeshInfo mesh_info(const PolygonSoup& soup) {
  MeshInfo info;
  info.file_vertices = static_cast<int>(soup.V.rows());
  info.file_faces = static_cast<int>(soup.faces.size());
  for (const std::string& w : soup.warnings.messages) info.findings.push_back({Finding::Severity::Warning, w});
  const ValidatedMesh mesh = validate(soup);
  info.findings.insert(info.findings.end(), mesh.findings.begin(), mesh.findings.end());
  if (mesh.ok())
    info.topology = topology(Mesh(static_cast<int>(mesh.V.rows()), mesh.F), mesh.V);
  else
    info.error_summary = mesh.error_summary();
  return info;
}

MeshInfo mesh_info(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  PolygonSoup soup;
  soup.V = V;
  for (int f = 0; f < F.rows(); ++f) soup.faces.push_back({F(f, 0), F(f, 1), F(f, 2)});
  return mesh_info(soup);
}

MeshInfo input_info(const std::string& path, const ProgressSink& progress) {
  if (is_cad_path(path)) {
    const CadMesh cad = read_cad(path, {}, progress);
    PolygonSoup soup;
    soup.V = cad.V;
    for (Eigen::Index f = 0; f < cad.F.rows(); ++f) soup.faces.push_back({cad.F(f, 0), cad.F(f, 1), cad.F(f, 2)});
    soup.warnings = cad.warnings;
    MeshInfo info = mesh_info(soup);
    info.from_cad = true;
    info.cad_surfaces = static_cast<int>(cad.surfaces.size());
    info.cad_curves = static_cast<int>(cad.curves.size());
    return info;
  }
  if (!is_domain_spec_path(path)) {
    if (progress) progress("reading " + path);
    return mesh_info(read_mesh(path));
  }
  const DomainMesh domain = triangulate_domain(read_domain_spec(path), progress);
  return mesh_info(domain.V, domain.F);
}

std::string mesh_info_json(const MeshInfo& info) {
  nlohmann::json j = info.topology ? topology_json(*info.topology)
                                   : nlohmann::json{{"vertices", info.file_vertices}, {"faces", info.file_faces}};
  if (info.from_cad) {
    j["cad_surfaces"] = info.cad_surfaces;
    j["cad_curves"] = info.cad_curves;
  }
  j["valid"] = info.valid();
  j["findings"] = nlohmann::json::array();
  for (const Finding& f : info.findings) j["findings"].push_back({{"severity", severity_name(f.severity)}, {"message", f.message}});
  require_finite_json(j, "info");
  return j.dump(2);
}

std::string mesh_info_text(const MeshInfo& info) {
  std::ostringstream out;
  if (const auto& t = info.topology) {
    out << "vertices " << t->vertices << ", edges " << t->edges << ", faces " << t->faces << "\n"
        << "euler characteristic " << t->euler << ", genus " << t->genus << ", components " << t->components << "\n"
        << "boundary loops " << t->boundary_loop_sizes.size() << "\n";
    for (std::size_t i = 0; i < t->boundary_loop_sizes.size(); ++i)
      out << "  loop " << i << ": " << t->boundary_loop_sizes[i] << " edges, length " << t->boundary_loop_lengths[i] << "\n";
  } else {
    out << "as read: vertices " << info.file_vertices << ", faces " << info.file_faces << " (not a valid mesh)\n";
  }
  if (info.from_cad) out << "CAD surfaces " << info.cad_surfaces << ", CAD curves " << info.cad_curves << "\n";
  for (const Finding& f : info.findings) out << severity_name(f.severity) << ": " << f.message << "\n";
  return out.str();
}

}  // namespace rq
