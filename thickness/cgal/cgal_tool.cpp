// cgal_tool: CGAL's Shape Diameter Function and segmentation for thickness-bench.
//
// A small executable, run once per call by thickness/cgal_run.py (one process per call, so a
// CGAL failure or crash on a bad mesh ends this process, never the Python one). setup.py
// compiles it against the system's CGAL >= 5.5 headers into thickness/_cgal_tool.
//
// Protocol (all binary numbers little-endian, as the host writes them):
//   stdin:  one ASCII line "COMMAND nv nf ARGS...\n", then V (nv*3 float64), F (nf*3 int64),
//           then for "segment" the values (nf float64, CGAL's linear normalisation in [0, 1]).
//   stdout: the results of the command (below), nothing else.
//   stderr: lines "warning: ..." (CGAL's warnings) and, on failure, one line "error: ...";
//           exit status 0 on success, 2 on a refused mesh or a CGAL failure.
//
// Commands:
//   sdf nv nf RAYS CONE_RADIANS POSTPROCESS(0|1) THREADS
//       CGAL::sdf_values without post-processing (the raw diameters, -1 where no ray gave a
//       value), computed on THREADS threads over contiguous ranges of facets (see
//       raw_sdf_values: the same values as CGAL's one-thread call, bit for bit), then, if POSTPROCESS, CGAL::sdf_values_postprocessing on them (exactly what
//       sdf_values(..., postprocess=true) computes: fill, bilateral filter, linear
//       normalisation). Writes raw (nf float64), final (nf float64: raw again without
//       post-processing), unfilled (nf uint8: 1 where the facet had no value and CGAL's
//       one-pass neighbour fill found none, so CGAL gave it the minimum), min, max (float64:
//       the pair sdf_values returns) and seconds_rays, seconds (float64: the SDF rays, and
//       rays + post-processing).
//   segment nv nf CLUSTERS LAMBDA
//       CGAL::segmentation_from_sdf_values with output_cluster_ids false, then again with
//       true. Writes segments (nf int64), clusters (nf int64), seconds (float64).
//   faces nv nf
//       The facets as CGAL's Surface_mesh holds them, by face index (nf*3 int64), to check
//       that face index i is input row i.
//   stages nv nf CLUSTERS LAMBDA
//       The intermediate arrays of segmentation_from_sdf_values, computed with CGAL's own
//       classes as Surface_mesh_segmentation::partition calls them (for comparing ours step by
//       step): log-normalised values (nf), k-means centres (CLUSTERS), initial labels (nf
//       int64), probabilities (CLUSTERS*nf, by cluster), edge count ne (int64), edges (ne*2
//       int64), weights (ne), labels after the graph cut (nf int64), min cut (float64).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/mesh_segmentation.h>
#include <CGAL/version.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#if CGAL_VERSION_NR < 1050501000
#error "thickness-bench needs CGAL >= 5.5"
#endif

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef boost::graph_traits<Mesh>::face_descriptor face_descriptor;
typedef boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;

namespace {

// A refused input: becomes "error: ..." and exit status 2.
struct Refused : std::runtime_error {
  explicit Refused(const std::string& what) : std::runtime_error(what) {}
};

std::string one_line(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return text;
}

void warning_handler(const char* type, const char* expr, const char* file, int line,
                     const char* msg) {
  std::cerr << "warning: CGAL " << type << ": " << one_line(msg ? msg : "") << " (" << expr
            << ", " << file << ":" << line << ")" << std::endl;
}

template <class T>
std::vector<T> read_array(std::size_t count, const char* what) {
  std::vector<T> out(count);
  if (count && std::fread(out.data(), sizeof(T), count, stdin) != count) {
    throw Refused(std::string("truncated input: expected ") + std::to_string(count) + " " +
                  what);
  }
  return out;
}

template <class T>
void write_array(const std::vector<T>& values) {
  if (!values.empty()) std::fwrite(values.data(), sizeof(T), values.size(), stdout);
}

void write_double(double value) { std::fwrite(&value, sizeof(double), 1, stdout); }

// The first reason (facet index and vertices) that the facets are no polygon mesh, or "".
std::string first_defect(const std::vector<std::vector<std::size_t> >& polygons) {
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> directed;
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    const std::vector<std::size_t>& p = polygons[f];
    if (p[0] == p[1] || p[1] == p[2] || p[2] == p[0]) {
      std::ostringstream out;
      out << "facet " << f << " repeats a vertex (" << p[0] << ", " << p[1] << ", " << p[2]
          << ")";
      return out.str();
    }
    for (int i = 0; i < 3; ++i) {
      std::pair<std::size_t, std::size_t> edge(p[i], p[(i + 1) % 3]);
      std::pair<std::map<std::pair<std::size_t, std::size_t>, std::size_t>::iterator, bool> it =
          directed.insert(std::make_pair(edge, f));
      if (!it.second) {
        std::ostringstream out;
        out << "edge " << edge.first << " -> " << edge.second << " is used by facets "
            << it.first->second << " and " << f
            << " in one direction (a duplicate facet, a non-manifold edge or inconsistent "
               "orientation)";
        return out.str();
      }
    }
  }
  return "a vertex is singular (its facets form more than one fan: a non-manifold vertex)";
}

// The mesh, face index i being input row i (checked).
Mesh build_mesh(const std::vector<double>& V, const std::vector<std::int64_t>& F) {
  const std::size_t nv = V.size() / 3, nf = F.size() / 3;
  std::vector<Point> points;
  points.reserve(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    points.push_back(Point(V[3 * i], V[3 * i + 1], V[3 * i + 2]));
  }
  std::vector<std::vector<std::size_t> > polygons(nf, std::vector<std::size_t>(3));
  for (std::size_t f = 0; f < nf; ++f) {
    for (int i = 0; i < 3; ++i) {
      const std::int64_t v = F[3 * f + i];
      if (v < 0 || static_cast<std::size_t>(v) >= nv) {
        throw Refused("facet " + std::to_string(f) + " names vertex " + std::to_string(v) +
                      ", outside 0.." + std::to_string(nv ? nv - 1 : 0));
      }
      polygons[f][i] = static_cast<std::size_t>(v);
    }
  }
  if (!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons)) {
    throw Refused(
        "CGAL refuses the facets: is_polygon_soup_a_polygon_mesh() is false, the facets are "
        "not an oriented 2-manifold CGAL's Surface_mesh can hold: " +
        first_defect(polygons));
  }
  Mesh mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  if (num_faces(mesh) != nf) {
    throw Refused("CGAL's Surface_mesh holds " + std::to_string(num_faces(mesh)) +
                  " facets of the " + std::to_string(nf) + " given");
  }
  // face index i must be input row i, with the input's vertex numbering, up to rotation
  std::size_t f = 0;
  for (face_descriptor fd : faces(mesh)) {
    if (static_cast<std::size_t>(fd.idx()) != f) {
      throw Refused("CGAL's face indices are not 0..nf-1 in order");
    }
    std::vector<std::size_t> got;
    for (halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(fd, mesh), mesh)) {
      got.push_back(static_cast<std::size_t>(target(h, mesh).idx()));
    }
    bool same = false;
    for (int r = 0; r < 3 && !same; ++r) {
      same = got.size() == 3 && got[r] == polygons[f][0] && got[(r + 1) % 3] == polygons[f][1] &&
             got[(r + 2) % 3] == polygons[f][2];
    }
    if (!same) {
      throw Refused("CGAL's face " + std::to_string(f) + " is not input facet " +
                    std::to_string(f) + ": face order would not be file order");
    }
    ++f;
  }
  return mesh;
}

double seconds_since(std::chrono::steady_clock::time_point began) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
}

// CGAL::sdf_values(mesh, sdf, cone, rays, false) on `threads` threads. That call builds one
// internal::SDF_calculation (its AABB tree, fast bounding-box mode, the segment length from
// the tree's diagonal) and runs its const calculate_sdf_values over every face, each face's
// value depending on that face and the tree alone; here the same object runs it over
// `threads` contiguous ranges at once, each thread writing only its own faces' entries, then
// takes the same min/max. CGAL 5.5's segmentation has no parallel mode of its own (no
// Parallel_tag, no TBB path), which is why this is done here.
std::pair<double, double> raw_sdf_values(const Mesh& mesh,
                                         Mesh::Property_map<face_descriptor, double> sdf,
                                         double cone, std::size_t rays, std::size_t threads) {
  typedef boost::property_map<Mesh, boost::vertex_point_t>::const_type Points;
  typedef CGAL::internal::SDF_calculation<Mesh, Points, Kernel, true> Calculation;
  const Calculation calculation(mesh, get(CGAL::vertex_point, mesh), false, true, Kernel());
  const std::size_t nf = num_faces(mesh);
  threads = std::max<std::size_t>(1, std::min(threads, nf));
  std::vector<std::thread> workers;
  std::vector<std::exception_ptr> failures(threads);
  for (std::size_t t = 0; t < threads; ++t) {
    auto first = std::next(faces(mesh).begin(), static_cast<std::ptrdiff_t>(nf * t / threads));
    auto last = std::next(faces(mesh).begin(), static_cast<std::ptrdiff_t>(nf * (t + 1) / threads));
    workers.emplace_back([&calculation, &failures, sdf, first, last, cone, rays, t]() {
      try {
        calculation.calculate_sdf_values(first, last, cone, rays, sdf);
      } catch (...) {
        failures[t] = std::current_exception();
      }
    });
  }
  for (std::thread& worker : workers) worker.join();
  for (const std::exception_ptr& failure : failures) {
    if (failure) std::rethrow_exception(failure);
  }
  return CGAL::internal::Postprocess_sdf_values<Mesh>().min_max_value(mesh, sdf);
}

void run_sdf(Mesh& mesh, std::size_t rays, double cone, bool postprocess, std::size_t threads) {
  const std::size_t nf = num_faces(mesh);
  Mesh::Property_map<face_descriptor, double> sdf =
      mesh.add_property_map<face_descriptor, double>("f:sdf", 0.0).first;
  std::chrono::steady_clock::time_point began = std::chrono::steady_clock::now();
  std::pair<double, double> range = raw_sdf_values(mesh, sdf, cone, rays, threads);
  const double seconds_rays = seconds_since(began);
  std::vector<double> raw(nf);
  std::vector<std::uint8_t> has(nf), unfilled(nf, 0);
  std::size_t valued = 0;
  for (face_descriptor fd : faces(mesh)) {
    raw[fd.idx()] = sdf[fd];
    has[fd.idx()] = sdf[fd] != -1.0;
    valued += has[fd.idx()];
  }
  if (valued == 0) {
    throw Refused(
        "CGAL's sdf_values gave no facet a value (no ray from any facet met the mesh's "
        "inside): the mesh is open, flat or inside out");
  }
  if (postprocess) {
    // CGAL's check_missing_sdf_values is one pass in face order, values filled earlier in the
    // pass counting: the facets it leaves without a value get the minimum
    for (face_descriptor fd : faces(mesh)) {
      if (has[fd.idx()]) continue;
      for (halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(fd, mesh), mesh)) {
        face_descriptor g = face(opposite(h, mesh), mesh);
        if (g != boost::graph_traits<Mesh>::null_face() && has[g.idx()]) {
          has[fd.idx()] = 1;
          break;
        }
      }
      if (!has[fd.idx()]) unfilled[fd.idx()] = 1;
    }
    range = CGAL::sdf_values_postprocessing(mesh, sdf);
  }
  const double seconds = seconds_since(began);
  std::vector<double> final_values(nf);
  for (face_descriptor fd : faces(mesh)) final_values[fd.idx()] = sdf[fd];
  write_array(raw);
  write_array(final_values);
  write_array(unfilled);
  write_double(range.first);
  write_double(range.second);
  write_double(seconds_rays);
  write_double(seconds);
}

Mesh::Property_map<face_descriptor, double> values_map(Mesh& mesh,
                                                         const std::vector<double>& values) {
  Mesh::Property_map<face_descriptor, double> sdf =
      mesh.add_property_map<face_descriptor, double>("f:sdf", 0.0).first;
  for (face_descriptor fd : faces(mesh)) {
    const double v = values[fd.idx()];
    if (!(v >= 0.0 && v <= 1.0)) {
      throw Refused("value of facet " + std::to_string(fd.idx()) +
                    " is outside [0, 1]: CGAL's segmentation takes linearly normalised values");
    }
    sdf[fd] = v;
  }
  return sdf;
}

void run_segment(Mesh& mesh, const std::vector<double>& values, std::size_t clusters,
                 double lambda) {
  const std::size_t nf = num_faces(mesh);
  if (nf < clusters) {
    throw Refused("CGAL needs at least as many facets as clusters");
  }
  Mesh::Property_map<face_descriptor, double> sdf = values_map(mesh, values);
  Mesh::Property_map<face_descriptor, std::size_t> ids =
      mesh.add_property_map<face_descriptor, std::size_t>("f:sid", 0).first;
  std::chrono::steady_clock::time_point began = std::chrono::steady_clock::now();
  CGAL::segmentation_from_sdf_values(mesh, sdf, ids, clusters, lambda, false);
  const double seconds = seconds_since(began);
  std::vector<std::int64_t> segments(nf), cluster_ids(nf);
  for (face_descriptor fd : faces(mesh)) segments[fd.idx()] = static_cast<std::int64_t>(ids[fd]);
  CGAL::segmentation_from_sdf_values(mesh, sdf, ids, clusters, lambda, true);
  for (face_descriptor fd : faces(mesh)) {
    cluster_ids[fd.idx()] = static_cast<std::int64_t>(ids[fd]);
  }
  write_array(segments);
  write_array(cluster_ids);
  write_double(seconds);
}

void run_faces(const Mesh& mesh) {
  std::vector<std::int64_t> out;
  for (face_descriptor fd : faces(mesh)) {
    for (halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(fd, mesh), mesh)) {
      out.push_back(static_cast<std::int64_t>(target(h, mesh).idx()));
    }
  }
  write_array(out);
}

// Surface_mesh_segmentation::partition, step by step with CGAL's own classes and code.
void run_stages(Mesh& mesh, const std::vector<double>& values, std::size_t clusters,
                double lambda) {
  const std::size_t nf = num_faces(mesh);
  Mesh::Property_map<face_descriptor, double> sdf = values_map(mesh, values);
  lambda = (std::max)(0.0, lambda) * 100.0;  // CGAL_SMOOTHING_LAMBDA_MULTIPLIER
  std::vector<double> x;
  for (face_descriptor fd : faces(mesh)) x.push_back(std::log(sdf[fd] * 5.0 + 1) / std::log(6.0));
  CGAL::internal::K_means_clustering k_means(
      clusters, x, CGAL::internal::K_means_clustering::PLUS_INITIALIZATION, 1, 10);
  std::vector<double> centres;
  k_means.fill_with_centers(centres);
  CGAL::internal::Expectation_maximization fitter(
      clusters, x, CGAL::internal::Expectation_maximization::K_MEANS_INITIALIZATION, 1);
  std::vector<std::size_t> labels;
  fitter.fill_with_center_ids(labels);
  std::vector<std::vector<double> > probabilities;
  fitter.fill_with_probabilities(probabilities);
  std::vector<std::int64_t> initial(labels.begin(), labels.end());
  std::vector<double> flat;
  for (const std::vector<double>& row : probabilities) flat.insert(flat.end(), row.begin(), row.end());
  for (std::vector<double>& row : probabilities) {
    for (double& p : row) {
      p = (std::max)(-std::log((std::max)(p, 5e-6)), std::numeric_limits<double>::epsilon());
    }
  }
  std::vector<std::pair<std::size_t, std::size_t> > edges;
  std::vector<double> weights;
  for (boost::graph_traits<Mesh>::edge_descriptor ed : CGAL::edges(mesh)) {
    halfedge_descriptor hd = halfedge(ed, mesh), ohd = opposite(hd, mesh);
    if (face(hd, mesh) == boost::graph_traits<Mesh>::null_face() ||
        face(ohd, mesh) == boost::graph_traits<Mesh>::null_face()) {
      continue;
    }
    edges.push_back(std::make_pair(static_cast<std::size_t>(face(hd, mesh).idx()),
                                   static_cast<std::size_t>(face(ohd, mesh).idx())));
    const Point a = mesh.point(target(hd, mesh)), b = mesh.point(target(prev(hd, mesh), mesh));
    const Point c = mesh.point(target(next(hd, mesh), mesh));
    const Point d = mesh.point(target(next(ohd, mesh), mesh));
    double n_angle = CGAL::to_double(CGAL::approximate_dihedral_angle(a, b, c, d)) / 180.0;
    bool concave = n_angle > 0;
    double angle = 1 + ((concave ? -1 : +1) * n_angle);
    if (!concave) angle *= 0.08;
    weights.push_back(-std::log((std::max)(angle, 5e-6)) * lambda);
  }
  double cut = CGAL::alpha_expansion_graphcut(edges, weights, probabilities, labels,
                                              CGAL::Alpha_expansion_MaxFlow_tag());
  write_array(x);
  write_array(centres);
  write_array(initial);
  write_array(flat);
  std::int64_t ne = static_cast<std::int64_t>(edges.size());
  std::fwrite(&ne, sizeof(ne), 1, stdout);
  std::vector<std::int64_t> edge_array;
  for (const std::pair<std::size_t, std::size_t>& e : edges) {
    edge_array.push_back(static_cast<std::int64_t>(e.first));
    edge_array.push_back(static_cast<std::int64_t>(e.second));
  }
  write_array(edge_array);
  write_array(weights);
  std::vector<std::int64_t> final_labels(labels.begin(), labels.end());
  write_array(final_labels);
  write_double(cut);
  (void)nf;
}

}  // namespace

int main() {
  CGAL::set_error_behaviour(CGAL::THROW_EXCEPTION);
  CGAL::set_warning_handler(warning_handler);
  try {
    std::string header;
    int c;
    while ((c = std::fgetc(stdin)) != EOF && c != '\n') header.push_back(static_cast<char>(c));
    std::istringstream in(header);
    std::string command;
    long long nv = -1, nf = -1;
    in >> command >> nv >> nf;
    if (!in || nv < 0 || nf < 0) throw Refused("bad header line: '" + header + "'");
    if (command == "version") {
      std::cout << CGAL_VERSION_STR << std::endl;
      return 0;
    }
    std::vector<double> V = read_array<double>(3 * static_cast<std::size_t>(nv), "vertex coordinates");
    std::vector<std::int64_t> F = read_array<std::int64_t>(3 * static_cast<std::size_t>(nf), "facet indices");
    if (command == "sdf") {
      std::size_t rays;
      double cone;
      int postprocess;
      std::size_t threads;
      in >> rays >> cone >> postprocess >> threads;
      if (!in) throw Refused("sdf needs RAYS CONE_RADIANS POSTPROCESS THREADS");
      Mesh mesh = build_mesh(V, F);
      run_sdf(mesh, rays, cone, postprocess != 0, threads);
    } else if (command == "segment" || command == "stages") {
      std::size_t clusters;
      double lambda;
      in >> clusters >> lambda;
      if (!in) throw Refused(command + " needs CLUSTERS LAMBDA");
      std::vector<double> values = read_array<double>(static_cast<std::size_t>(nf), "values");
      Mesh mesh = build_mesh(V, F);
      if (command == "segment") {
        run_segment(mesh, values, clusters, lambda);
      } else {
        run_stages(mesh, values, clusters, lambda);
      }
    } else if (command == "faces") {
      Mesh mesh = build_mesh(V, F);
      run_faces(mesh);
    } else {
      throw Refused("unknown command '" + command + "'");
    }
    std::fflush(stdout);
    return 0;
  } catch (const CGAL::Failure_exception& e) {
    std::cerr << "error: CGAL " << one_line(e.what()) << std::endl;
  } catch (const Refused& e) {
    std::cerr << "error: " << one_line(e.what()) << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "error: " << one_line(e.what()) << std::endl;
  }
  return 2;
}
