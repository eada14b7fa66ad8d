// graphcvt-bench-speed [--quick] [--json OUT] [--threads N] [--cases A,B,...] [--data DIR] [--fit-budget S]
//                      [--repeats N]
// The speed benchmark of issue 4: for each case (bench_cases.h), on one run, the cost of one F + grad F evaluation
// with the reference (whole-soup) and the fast clipper, single thread, their ratio and their largest difference,
// then a full fit with the fast clipper, single thread, and the peak memory of that fit.
//
// Each case runs in fresh child processes (this program re-executed with --case NAME --part eval|fit), so that
// the peak resident memory (VmHWM) belongs to that case alone; the fit's child resets the peak just before the
// fit, so the figure is what fitting needs with the mesh already in memory.
#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "bench_cases.h"
#include "graphcvt/clipped_cells.h"
#include "graphcvt/domain.h"
#include "graphcvt/energy.h"
#include "graphcvt/fit.h"
#include "graphcvt/sampling.h"
#include "graphcvt/surface_heat.h"
#include "graphcvt/vertex_labels.h"
#include "graphcvt/voronoi_neighbours.h"

#ifndef GRAPHCVT_DEFAULT_DATA_DIR
#define GRAPHCVT_DEFAULT_DATA_DIR "../shared/data/quaternius"
#endif
#ifndef GRAPHCVT_BUILD_TYPE
#define GRAPHCVT_BUILD_TYPE "unknown"
#endif

namespace {

using nlohmann::ordered_json;
using namespace graphcvt;
using Clock = std::chrono::steady_clock;

constexpr const char* usage =
    "usage: graphcvt-bench-speed [--quick] [--json OUT] [--threads N] [--cases A,B,...] [--data DIR]\n"
    "                            [--fit-budget SECONDS] [--repeats N] [--list]\n"
    "  --quick       smallest case of each group, few repeats (a test of the benchmark itself)\n"
    "  --json OUT    also write the rows (and the machine) as JSON\n"
    "  --threads N   add a column: fast path with N threads (and check its bits equal 1 thread's)\n"
    "  --fit-budget  cancel a fit that runs longer (reported as cancelled); default 300\n"
    "  --repeats N   evaluations timed per path (median); default by size\n"
    "  --data DIR    the quaternius folder; default $GRAPHCVT_DATA_DIR or shared/data beside the repo\n";

struct Options {
  bool quick = false;
  std::string json_path;
  int threads = 1;  // extra multi-thread column when > 1
  std::vector<std::string> cases;
  std::string data_dir = GRAPHCVT_DEFAULT_DATA_DIR;
  double fit_budget = 300;
  int repeats = 0;  // 0: by size
  // Internal: one case in this process.
  std::string child_case, child_part;
};

double milliseconds_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// A field of /proc/self/status in MiB ("VmHWM" = peak resident set, "VmRSS" = current).
double status_mib(const std::string& field) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind(field + ":", 0) == 0) return std::stod(line.substr(field.size() + 1)) / 1024.0;  // kB
  return -1;
}

// Sets the peak resident set to the current one (Linux: "5" > /proc/PID/clear_refs), after giving freed heap
// back to the system. False where the kernel does not allow it.
bool reset_peak_memory() {
  malloc_trim(0);
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  clear.close();
  return static_cast<bool>(clear);
}

// Timed evaluations per path for a soup of this size: many on the small cases, few on the big ones.
int default_repeats(std::size_t triangles, bool reference, bool quick) {
  if (quick) return reference ? 2 : 3;
  if (reference) return triangles <= 40000 ? 7 : 5;
  if (triangles <= 40000) return 21;
  if (triangles <= 100000) return 15;
  return triangles <= 300000 ? 9 : 5;
}

// The case's mesh and graph brought to the fit's units (bbox centred, diagonal 1), where h = 0.02 gives the
// paper's sample counts; the times do not depend on the units.
struct NormalisedCase {
  Points V, X;
  Triangles T;
  Segments E;
};

NormalisedCase normalise(const bench::BenchCase& c) {
  const Vec3 lo = c.V.colwise().minCoeff(), hi = c.V.colwise().maxCoeff();
  const Vec3 centre = 0.5 * (lo + hi);
  const double scale = 1.0 / (hi - lo).norm();
  return {(c.V.rowwise() - centre.transpose()) * scale, (c.graph.joints.rowwise() - centre.transpose()) * scale, c.T,
          c.graph.segments};
}

ordered_json describe(const bench::BenchCase& c) {
  ordered_json row;
  row["case"] = c.spec.name;
  row["group"] = c.spec.group;
  row["character"] = c.spec.character;
  row["subdivisions"] = c.spec.subdivisions;
  row["triangles"] = c.T.rows();
  row["vertices"] = c.V.rows();
  row["bones"] = c.bones.size();
  row["weighted_bones"] = c.weighted_bones;
  row["fitted_bones"] = c.graph.fitted_bones.size();
  row["joints"] = c.graph.joints.rows();
  row["segments"] = c.graph.segments.rows();
  return row;
}

// Largest differences between two evaluations, each relative to the size of the quantity: masses and cell
// energies to the largest cell's, centroids to the bbox diagonal (1 here), F to |F|, gradient rows to the largest
// row norm. A centroid is compared only where the cell is not empty (mass above 1e-9 of the largest): a sample
// outside the mesh has an empty cell, which one clipper gives as 0 and the other as rounding (1e-21), and
// whose "centroid" is then noise; its mass, energy and gradient terms are still compared.
ordered_json relative_differences(const Energy& fast, const Energy& reference, const Points& P) {
  double mass_scale = 0, energy_scale = 0, gradient_scale = 0;
  double mass = 0, centroid = 0, energy = 0, gradient = 0;
  for (const CellMoments& r : reference.cells) mass_scale = std::max(mass_scale, std::abs(r.mass));
  int empty_cells = 0;
  for (std::size_t k = 0; k < reference.cells.size(); ++k) {
    const CellMoments &f = fast.cells[k], &r = reference.cells[k];
    energy_scale = std::max(energy_scale, std::abs(r.energy));
    mass = std::max(mass, std::abs(f.mass - r.mass));
    energy = std::max(energy, std::abs(f.energy - r.energy));
    if (std::min(f.mass, r.mass) <= 1e-9 * mass_scale) {
      ++empty_cells;
      continue;
    }
    const Vec3 p = P.row(k).transpose();
    centroid = std::max(centroid, (f.centroid_or(p) - r.centroid_or(p)).norm());
  }
  for (Eigen::Index i = 0; i < reference.gradient.rows(); ++i) {
    gradient_scale = std::max(gradient_scale, reference.gradient.row(i).norm());
    gradient = std::max(gradient, (fast.gradient.row(i) - reference.gradient.row(i)).norm());
  }
  auto ratio = [](double d, double s) { return s > 0 ? d / s : d; };
  ordered_json out;
  out["mass"] = ratio(mass, mass_scale);
  out["centroid"] = centroid;  // the bbox diagonal is 1
  out["cell_energy"] = ratio(energy, energy_scale);
  out["F"] = ratio(std::abs(fast.value - reference.value), std::abs(reference.value));
  out["gradient"] = ratio(gradient, gradient_scale);
  double worst = 0;
  for (const auto& [key, value] : out.items()) worst = std::max(worst, value.get<double>());
  out["max"] = worst;
  out["empty_cells"] = empty_cells;
  return out;
}

bool same_bits(const Energy& a, const Energy& b) {
  if (a.value != b.value || a.gradient != b.gradient || a.cells.size() != b.cells.size()) return false;
  for (std::size_t k = 0; k < a.cells.size(); ++k)
    if (a.cells[k].mass != b.cells[k].mass || a.cells[k].first_moment != b.cells[k].first_moment ||
        a.cells[k].energy != b.cells[k].energy)
      return false;
  return true;
}

// The fit's defaults (fit.h): gamma of Eq. 6 and h as a fraction of the bbox diagonal (section 4.1).
const double kGamma = FitOptions{}.gamma;
const double kH = FitOptions{}.h_fraction;

// Times `repeats` evaluations (after one untimed warm-up when `warm_up`); returns the per-evaluation times in ms and
// leaves the last result in `last`.
std::vector<double> time_evaluations(const Domain& domain, const NormalisedCase& n, const Samples& samples,
                                     ClipMethod method, int threads, int repeats, bool warm_up, Energy& last) {
  if (warm_up) last = evaluate_energy(domain, n.X, n.E, samples, kGamma, method, threads);
  std::vector<double> times;
  for (int r = 0; r < repeats; ++r) {
    const auto start = Clock::now();
    last = evaluate_energy(domain, n.X, n.E, samples, kGamma, method, threads);
    times.push_back(milliseconds_since(start));
  }
  return times;
}

// Where the time goes: the Delaunay part of an evaluation alone (the rest is clipping and integration).
void time_delaunay(const Points& P, int repeats, ordered_json& row) {
  std::vector<double> ms;
  std::size_t planes = 0;
  for (int r = 0; r < repeats; ++r) {
    const auto start = Clock::now();
    const VoronoiNeighbours voronoi = voronoi_neighbours(P);
    ms.push_back(milliseconds_since(start));
    planes = 0;
    for (const auto& neighbours : voronoi.site_neighbours) planes += neighbours.size();
  }
  row["delaunay_ms"] = median(ms);
  row["planes_per_cell"] = static_cast<double>(planes) / static_cast<double>(P.rows());
}

// The 5 ms target is stated for 100 samples: the same skeleton sampled finer or coarser to about 100.
void time_hundred_samples(const Domain& domain, const NormalisedCase& n, const Samples& samples, int repeats,
                          ordered_json& row) {
  double h = kH;
  Samples hundred = samples;
  for (int pass = 0; pass < 3; ++pass) {
    h *= static_cast<double>(hundred.size()) / 100.0;  // about 1/h samples
    hundred = sample_graph(n.X, n.E, h);
  }
  Energy energy;
  row["samples_100"] = hundred.size();
  row["fast_ms_100"] = median(time_evaluations(domain, n, hundred, ClipMethod::fast, 1, repeats, true, energy));
}

// Other clipping paths beside fast (the local clipper on closed soups) and reference, each with a column:
// "pipeline", the per-triangle clipper of docs/math.md ("Clipped cells").
const std::vector<std::string> kOtherMethods = {"pipeline"};

std::vector<std::pair<std::string, ClipMethod>> other_methods() {
  std::vector<std::pair<std::string, ClipMethod>> found;
  for (const std::string& name : kOtherMethods) {
    try {
      found.emplace_back(name, clip_method_from_name(name));
    } catch (const std::invalid_argument&) {
      // not in this version of the library
    }
  }
  return found;
}

// Child, part "eval": F + grad F at the case's own skeleton, reference and fast, single thread.
ordered_json measure_evaluation(const bench::BenchCase& c, const Options& options) {
  const NormalisedCase n = normalise(c);
  const auto prepare_start = Clock::now();
  const Domain domain = prepare_domain(n.V, n.T, /*with_tree=*/true);
  const double prepare_ms = milliseconds_since(prepare_start);
  const Samples samples = sample_graph(n.X, n.E, kH);
  const Points P = sample_positions(n.X, n.E, samples);
  ordered_json row = describe(c);
  row["samples"] = samples.size();
  row["prepare_domain_ms"] = prepare_ms;  // once per fit (twice in fit_graph: caller and normalised units)
  const std::size_t triangles = static_cast<std::size_t>(n.T.rows());

  const int fast_repeats = options.repeats > 0 ? options.repeats : default_repeats(triangles, false, options.quick);
  Energy fast;
  const std::vector<double> fast_ms =
      time_evaluations(domain, n, samples, ClipMethod::fast, 1, fast_repeats, true, fast);
  row["fast_ms"] = median(fast_ms);
  row["fast_ms_min"] = *std::min_element(fast_ms.begin(), fast_ms.end());
  row["fast_repeats"] = fast_repeats;
  std::cerr << "  " << c.spec.name << ": fast " << median(fast_ms) << " ms" << std::endl;
  time_delaunay(P, fast_repeats, row);
  time_hundred_samples(domain, n, samples, fast_repeats, row);

  std::vector<Energy> others;
  for (const auto& [name, method] : other_methods()) {
    others.emplace_back();
    row[name + "_ms"] =
        median(time_evaluations(domain, n, samples, method, 1, std::min(fast_repeats, 9), true, others.back()));
  }

  if (options.threads > 1) {
    Energy threaded;
    const std::vector<double> ms =
        time_evaluations(domain, n, samples, ClipMethod::fast, options.threads, fast_repeats, true, threaded);
    row["threads"] = options.threads;
    row["fast_threads_ms"] = median(ms);
    row["threads_same_bits"] = same_bits(threaded, fast);
  }

  if (c.spec.reference) {
    const int reference_repeats =
        options.repeats > 0 ? std::min(options.repeats, 5) : default_repeats(triangles, true, options.quick);
    Energy reference;
    const std::vector<double> reference_ms =
        time_evaluations(domain, n, samples, ClipMethod::reference, 1, reference_repeats, false, reference);
    row["reference_ms"] = median(reference_ms);
    row["reference_repeats"] = reference_repeats;
    row["ratio"] = median(reference_ms) / median(fast_ms);
    row["difference"] = relative_differences(fast, reference, P);
    for (std::size_t m = 0; m < others.size(); ++m)
      row[other_methods()[m].first + "_difference"] = relative_differences(others[m], reference, P);
    std::cerr << "  " << c.spec.name << ": reference " << median(reference_ms) << " ms" << std::endl;
  } else {
    row["reference_ms"] = nullptr;  // skipped on the big cases (CaseSpec::reference)
  }
  row["eval_peak_mib"] = status_mib("VmHWM");
  return row;
}

// Child, part "fit": the whole fit_graph with the fast clipper (local on closed soups, the pipeline on open ones),
// single thread, from the character's own skeleton: the paper's model, then the centring fit.
ordered_json measure_fit(const bench::BenchCase& c, const Options& options) {
  ordered_json row = describe(c);
  row["fit_rss_before_mib"] = status_mib("VmRSS");
  row["fit_peak_is_fit_only"] = reset_peak_memory();
  FitOptions fit_options;
  fit_options.method = ClipMethod::fast;
  fit_options.threads = 1;
  const auto start = Clock::now();
  bool over_budget = false;
  fit_options.progress = [&](int, int, double) {
    over_budget = milliseconds_since(start) > 1000 * options.fit_budget;
    return !over_budget;
  };
  const FitResult fit = fit_graph(c.V, c.T, c.graph.joints, c.graph.segments, fit_options);
  const double wall = milliseconds_since(start) / 1000;
  row["fit_seconds"] = fit.seconds;
  row["fit_wall_seconds"] = wall;
  row["iterations"] = fit.iterations;
  row["evaluations"] = fit.evaluations;
  row["rounds"] = fit.rounds;
  row["fit_samples"] = fit.samples.rows();
  row["fit_cancelled"] = fit.cancelled;
  row["fit_ms_per_evaluation"] = fit.evaluations ? 1000 * fit.seconds / fit.evaluations : 0.0;
  row["fit_peak_mib"] = status_mib("VmHWM");
  // The same for the centring fit (the add-on's default), from the same skeleton.
  reset_peak_memory();
  fit_options.model = FitModel::centring;
  const FitResult centring = fit_graph(c.V, c.T, c.graph.joints, c.graph.segments, fit_options);
  row["centring_fit_seconds"] = centring.seconds;
  row["centring_iterations"] = centring.iterations;
  row["centring_evaluations"] = centring.evaluations;
  row["centring_rounds"] = centring.rounds;
  row["centring_fit_cancelled"] = centring.cancelled;
  row["centring_fit_peak_mib"] = status_mib("VmHWM");
  // The segmentation both fits end with, alone, on the centring fit's joints: heat (the default) and the cells.
  reset_peak_memory();
  auto timer = Clock::now();
  HeatOptions heat;
  heat.threads = 1;
  for (bool link : c.graph.segment_is_link) heat.labelling.push_back(!link);  // as fit_bones does
  heat_labels(c.V, c.T, centring.joints, c.graph.segments, heat);
  row["heat_segmentation_seconds"] = milliseconds_since(timer) / 1000;
  row["heat_segmentation_peak_mib"] = status_mib("VmHWM");
  timer = Clock::now();
  const Samples samples = sample_graph(centring.joints, c.graph.segments,
                                       0.02 * (c.V.colwise().maxCoeff() - c.V.colwise().minCoeff()).norm());
  nearest_sample(c.V, sample_positions(centring.joints, c.graph.segments, samples));
  row["cells_segmentation_seconds"] = milliseconds_since(timer) / 1000;
  return row;
}

int run_child(const Options& options) {
  const bench::BenchCase c = bench::load_case(bench::find_case(options.child_case), options.data_dir);
  const ordered_json row = options.child_part == "fit" ? measure_fit(c, options) : measure_evaluation(c, options);
  std::cout << "ROW " << row.dump() << std::endl;
  return 0;
}

std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (char ch : text) quoted += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return quoted + "'";
}

// Runs this program on one case and part in a fresh process; returns its row.
ordered_json run_in_child(const std::string& case_name, const std::string& part, const Options& options) {
  std::ostringstream command;
  command << shell_quote(std::filesystem::read_symlink("/proc/self/exe").string()) << " --case "
          << shell_quote(case_name) << " --part " << part << " --data " << shell_quote(options.data_dir)
          << " --threads " << options.threads << " --fit-budget " << options.fit_budget << " --repeats "
          << options.repeats << (options.quick ? " --quick" : "");
  FILE* pipe = popen(command.str().c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot start " + command.str());
  std::string output;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = pclose(pipe);
  const std::size_t at = output.rfind("ROW ");
  if (status != 0 || at == std::string::npos)
    throw std::runtime_error("case " + case_name + " (" + part + ") failed with status " + std::to_string(status));
  return ordered_json::parse(output.substr(at + 4));
}

std::string first_line_of(const std::string& path, const std::string& prefix) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(prefix, 0) == 0) return line.substr(prefix.size());
  return "";
}

ordered_json machine_description(const Options& options) {
  ordered_json machine;
  std::string cpu = first_line_of("/proc/cpuinfo", "model name\t: ");
  machine["cpu"] = cpu;
  machine["hardware_threads"] = std::thread::hardware_concurrency();
  std::string os = first_line_of("/etc/os-release", "PRETTY_NAME=");
  os.erase(std::remove(os.begin(), os.end(), '"'), os.end());
  machine["os"] = os;
  machine["compiler"] = __VERSION__;
  machine["build_type"] = GRAPHCVT_BUILD_TYPE;
  std::ifstream loadavg("/proc/loadavg");
  std::string load;
  std::getline(loadavg, load);
  machine["loadavg_at_start"] = load;
  ordered_json methods = {"fast", "reference"};
  for (const auto& other : other_methods()) methods.push_back(other.first);
  machine["clip_methods"] = methods;  // other work on the machine shows here
  machine["threads"] = "1 (fast and reference); extra column: " + std::to_string(options.threads);
  return machine;
}

std::string format(const ordered_json& value, const char* pattern) {
  if (value.is_null()) return "skipped";
  char text[64];
  std::snprintf(text, sizeof text, pattern, value.get<double>());
  return text;
}

// One line per case. Beside "fast ms", a column per other path the library has ("pipeline ms", "local ms");
// "f@100": the fast path with the skeleton sampled to about 100 samples (the target); "DT ms": the
// Delaunay part of an evaluation; "max rel": the largest fast-vs-reference difference (relative_differences).
void print_header(const Options& options) {
  std::printf("%-13s %8s %8s %3s %4s %9s", "case", "tris", "verts", "jnt", "smpl", "ref ms");
  for (const auto& other : other_methods()) std::printf(" %11s", (other.first + " ms").c_str());
  std::printf(" %8s %6s", "fast ms", "ratio");
  if (options.threads > 1) std::printf(" %8s", ("fast " + std::to_string(options.threads) + "t").c_str());
  std::printf(" %7s %6s %8s %7s %5s %5s %7s\n", "f@100", "DT ms", "max rel", "fit s", "iter", "eval", "peak MB");
}

void print_row(const ordered_json& row, const Options& options) {
  const ordered_json none;
  auto field = [&](const std::string& key) { return row.contains(key) ? row[key] : none; };
  std::printf("%-13s %8lld %8lld %3lld %4lld %9s", row["case"].get<std::string>().c_str(),
              row["triangles"].get<long long>(), row["vertices"].get<long long>(), row["joints"].get<long long>(),
              row["samples"].get<long long>(), format(field("reference_ms"), "%.1f").c_str());
  for (const auto& other : other_methods()) std::printf(" %11s", format(field(other.first + "_ms"), "%.2f").c_str());
  std::printf(" %8s %6s", format(field("fast_ms"), "%.2f").c_str(), format(field("ratio"), "%.0fx").c_str());
  if (options.threads > 1) std::printf(" %8s", format(field("fast_threads_ms"), "%.2f").c_str());
  const ordered_json difference = row.contains("difference") ? row["difference"]["max"] : none;
  std::string fit = format(field("fit_seconds"), "%.2f");
  if (row["fit_cancelled"].get<bool>()) fit = ">" + fit;
  std::printf(" %7s %6s %8s %7s %5d %5d %7.0f\n", format(field("fast_ms_100"), "%.2f").c_str(),
              format(field("delaunay_ms"), "%.2f").c_str(), format(difference, "%.0e").c_str(), fit.c_str(),
              row["iterations"].get<int>(), row["evaluations"].get<int>(), row["fit_peak_mib"].get<double>());
  std::fflush(stdout);
}

int run_all(const Options& options) {
  std::vector<std::string> names = options.cases;
  if (names.empty())
    for (const bench::CaseSpec& spec : bench::benchmark_cases()) {
      // --quick: the smallest case of each group.
      const bool first_of_group = names.empty() || bench::find_case(names.back()).group != spec.group;
      if (!options.quick || first_of_group) names.push_back(spec.name);
    }
  for (const std::string& name : names) bench::find_case(name);  // fail early on a typo

  const ordered_json machine = machine_description(options);
  std::printf("# %s, %s hardware threads, %s; %s build; evaluations and fits single-threaded; load %s\n",
              machine["cpu"].get<std::string>().c_str(), std::to_string(std::thread::hardware_concurrency()).c_str(),
              machine["os"].get<std::string>().c_str(), GRAPHCVT_BUILD_TYPE,
              machine["loadavg_at_start"].get<std::string>().c_str());
  print_header(options);
  ordered_json rows = ordered_json::array();
  for (const std::string& name : names) {
    std::cerr << name << std::endl;
    ordered_json row = run_in_child(name, "eval", options);
    const ordered_json fit = run_in_child(name, "fit", options);
    for (const auto& [key, value] : fit.items())  // the fit child's columns: both fits and the segmentations
      if (!row.contains(key)) row[key] = value;
    print_row(row, options);
    rows.push_back(row);
  }
  if (!options.json_path.empty()) {
    ordered_json document;
    document["machine"] = machine;
    document["quick"] = options.quick;
    document["rows"] = rows;
    std::ofstream(options.json_path) << document.dump(2) << "\n";
  }
  return 0;
}

Options parse_options(int argc, char** argv) {
  Options options;
  // Like the tests: $GRAPHCVT_DATA_DIR, or shared/data/quaternius beside the repository.
  if (const char* data = std::getenv("GRAPHCVT_DATA_DIR")) options.data_dir = data;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value");
      return argv[++i];
    };
    if (flag == "-h" || flag == "--help") {
      std::cout << usage;
      std::exit(0);
    } else if (flag == "--list") {
      for (const bench::CaseSpec& spec : bench::benchmark_cases())
        std::cout << spec.name << "\t" << spec.group << "\t" << spec.character << " x" << spec.subdivisions << "\n";
      std::exit(0);
    } else if (flag == "--quick")
      options.quick = true;
    else if (flag == "--json")
      options.json_path = value();
    else if (flag == "--threads")
      options.threads = std::stoi(value());
    else if (flag == "--data")
      options.data_dir = value();
    else if (flag == "--fit-budget")
      options.fit_budget = std::stod(value());
    else if (flag == "--repeats")
      options.repeats = std::stoi(value());
    else if (flag == "--cases") {
      std::stringstream list(value());
      for (std::string name; std::getline(list, name, ',');)
        if (!name.empty()) options.cases.push_back(name);
    } else if (flag == "--case")
      options.child_case = value();
    else if (flag == "--part")
      options.child_part = value();
    else
      throw std::invalid_argument("unknown option " + flag);
  }
  if (options.threads < 1) throw std::invalid_argument("--threads must be at least 1");
  return options;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  try {
    options = parse_options(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "graphcvt-bench-speed: " << e.what() << "\n" << usage;
    return 2;
  }
  try {
    return options.child_case.empty() ? run_all(options) : run_child(options);
  } catch (const std::exception& e) {
    std::cerr << "graphcvt-bench-speed: " << e.what() << "\n";
    return 1;
  }
}
