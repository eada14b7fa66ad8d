// graphcvt-fit MESH SKELETON.json [-o RESULT.json] [--weights-only] [--model paper|centring] [--pose-weight W]
//              [--cell-reach R] [--align] [--gamma G] [--h H] [--h-fraction F] [--method fast|pipeline|reference]
//              [--segmentation automatic|heat|cells] [--threads N] [--max-iterations N] [--no-links] [--no-mirror]
// Fits the skeleton's bones into the mesh (--weights-only: keeps them, only the vertex groups are made) and writes
// the result document (docs/formats.md). Any failure: one line on stderr and a non-zero exit code.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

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

double parse_number(const std::string& flag, const std::string& text) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(value)) throw UsageError(flag + " needs a number, got '" + text + "'");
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
      args.options.model = graphcvt::fit_model_from_name(value());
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
      args.options.method = graphcvt::clip_method_from_name(value());
    else if (flag == "--segmentation")
      args.options.segmentation = graphcvt::segmentation_from_name(value());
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
  args.mesh = positional[0];
  args.skeleton = positional[1];
  return args;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Arguments args = parse_arguments(argc, argv);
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
    std::cerr << "graphcvt-fit: error: " << e.what() << '\n' << usage;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "graphcvt-fit: error: " << e.what() << '\n';
    return 1;
  }
}
