// graphcvt-fit MESH SKELETON.json [-o RESULT.json] [--weights-only] [--model paper|centring] [--pose-weight W]
//              [--cell-reach R] [--align] [--gamma G] [--h H] [--h-fraction F] [--method fast|pipeline|reference]
//              [--segmentation automatic|heat|cells] [--threads N] [--max-iterations N] [--no-links] [--no-mirror]
// Fits the skeleton's bones into the mesh (--weights-only: keeps them, only the vertex groups are made) and writes
// the result document (docs/formats.md). Any failure: one line on stderr and a non-zero exit code.
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include "graphcvt/fit_bones.h"
#include "graphcvt/mesh_io.h"
#include "graphcvt/skeleton_json.h"

namespace {

constexpr const char* usage =
    "usage: graphcvt-fit MESH SKELETON.json [-o RESULT.json] [--weights-only] [--model paper|centring] "
    "[--pose-weight W] [--cell-reach R] [--align] [--gamma G] [--h H] [--h-fraction F]\n"
    "                    [--method fast|pipeline|reference] [--segmentation automatic|heat|cells] [--threads N] "
    "[--max-iterations N] [--no-links] [--no-mirror]\n";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Arguments {
  std::string mesh, skeleton, output;
  graphcvt::FitOptions options;
  graphcvt::SkeletonOptions skeleton_options;
};

// All of `text` as a finite number: '' (which stod's count of characters used let through as 0), ' 1' and '2x' are
// not numbers, nor are nan and inf; 1e999 is one, but beyond a double.
double parse_number(const std::string& flag, const std::string& text) {
  const std::string not_a_number = flag + " needs a number, got '" + text + "'";
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) throw UsageError(not_a_number);
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || std::isnan(value)) throw UsageError(not_a_number);
  if (std::isinf(value))
    throw UsageError(errno == ERANGE ? flag + " is out of range, got '" + text + "'" : not_a_number);
  return value;
}

// A whole number of at least `least` that fits an int: --threads 99999999999 and --max-iterations 2.5 are errors.
int parse_count(const std::string& flag, const std::string& text, int least) {
  const double value = parse_number(flag, text);
  if (value != std::floor(value) || value < least || value > std::numeric_limits<int>::max())
    throw UsageError(flag + " needs a whole number from " + std::to_string(least) + " to " +
                     std::to_string(std::numeric_limits<int>::max()) + ", got '" + text + "'");
  return static_cast<int>(value);
}

// One of the names the library knows (--model, --method, --segmentation); an unknown one is a usage error.
template <typename FromName>
auto parse_name(const std::string& text, FromName from_name) {
  try {
    return from_name(text);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

Arguments parse_arguments(int argc, char** argv) {
  Arguments args;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError(flag + " needs a value");
      return argv[++i];
    };
    if (flag == "-h" || flag == "--help") {
      std::cout << usage;
      std::exit(0);
    } else if (flag == "-o" || flag == "--output")
      args.output = value();
    else if (flag == "--model")
      args.options.model = parse_name(value(), graphcvt::fit_model_from_name);
    else if (flag == "--cell-reach")
      args.options.cell_reach = parse_number(flag, value());
    else if (flag == "--pose-weight")
      args.options.pose_weight = parse_number(flag, value());
    else if (flag == "--align")
      args.options.align = true;
    else if (flag == "--weights-only")
      args.options.move_joints = false;
    else if (flag == "--gamma")
      args.options.gamma = parse_number(flag, value());
    else if (flag == "--h") {
      args.options.h = parse_number(flag, value());
      if (!(args.options.h > 0)) throw UsageError("--h must be positive");  // 0 would mean "not given"
    } else if (flag == "--h-fraction")
      args.options.h_fraction = parse_number(flag, value());
    else if (flag == "--method")
      args.options.method = parse_name(value(), graphcvt::clip_method_from_name);
    else if (flag == "--segmentation")
      args.options.segmentation = parse_name(value(), graphcvt::segmentation_from_name);
    else if (flag == "--threads")
      args.options.threads = parse_count(flag, value(), 0);
    else if (flag == "--max-iterations")
      args.options.max_iterations = parse_count(flag, value(), 1);
    else if (flag == "--no-links")
      args.skeleton_options.link_unconnected = false;
    else if (flag == "--no-mirror")
      args.options.mirror = false;
    else if (!flag.empty() && flag[0] == '-')
      throw UsageError("unknown option " + flag);
    else
      positional.push_back(flag);
  }
  if (positional.size() != 2) throw UsageError("expected MESH and SKELETON.json");
  try {  // a value out of its range is a usage error too, found before any file is read
    graphcvt::check_fit_options(args.options);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  args.mesh = positional[0];
  args.skeleton = positional[1];
  return args;
}

// Before the fit: an output that cannot be written is found then, not after a long fit. Asked of the file system
// (access), nothing is made or removed: a check that opened the file to see had removed an existing write-only one,
// and made a dangling link's target.
void check_writable(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path file(path);
  bool writable;
  if (fs::exists(file, error)) {
    writable = !fs::is_directory(file, error) && access(path.c_str(), W_OK) == 0;
  } else {
    const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
    writable = fs::is_directory(folder, error) && access(folder.c_str(), W_OK | X_OK) == 0;
  }
  if (!writable) throw std::runtime_error("cannot write '" + path + "'");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Arguments args = parse_arguments(argc, argv);
    if (!args.output.empty()) check_writable(args.output);
    const graphcvt::MeshFile mesh = graphcvt::read_mesh(args.mesh);
    const std::vector<graphcvt::Bone> bones = graphcvt::read_skeleton_json(args.skeleton);
    const graphcvt::BoneFitResult result =
        graphcvt::fit_bones(mesh.V, mesh.T, bones, args.options, args.skeleton_options);
    const std::string document = graphcvt::bone_fit_result_json(result);
    if (args.output.empty()) {
      std::cout << document << '\n';
    } else {
      std::ofstream out(args.output);
      out << document << '\n';
      if (!out) throw std::runtime_error("cannot write '" + args.output + "'");
    }
    for (const std::string& warning : result.fit.warnings) std::cerr << "graphcvt-fit: warning: " << warning << '\n';
    std::cerr << "graphcvt-fit: fitted " << result.group_names.size() << " bones, " << result.fit.samples.rows()
              << " samples, " << result.fit.iterations << " iterations in " << result.fit.seconds << " s\n";
    return 0;
  } catch (const UsageError& e) {
    std::cerr << "graphcvt-fit: error: " << e.what() << " (see --help)\n";  // one line, as every error
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "graphcvt-fit: error: " << e.what() << '\n';
    return 1;
  }
}
