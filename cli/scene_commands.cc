// guidefleet scene check | generate | render
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include <cli/commands.h>
#include <sim/builtin_scenes.h>
#include <sim/scene_generator.h>
#include <sim/scene_json.h>
#include <sim/scene_render.h>

namespace gf::cli {
namespace {

struct CheckArgs {
  std::vector<std::string> files;
  bool quiet = false;
};

int RunCheck(const CheckArgs& args) {
  size_t invalid = 0;
  for (const std::string& file : args.files) {
    const sim::SceneParse parse = sim::ReadSceneFile(file);
    if (parse.scene) {
      if (!args.quiet) fmt::print("{}: ok ({} objects)\n", file, parse.scene->objects.size());
      continue;
    }
    ++invalid;
    fmt::print("{}\n", sim::FormatProblems(parse.problems, file));
  }
  if (args.files.size() > 1 && !args.quiet) {
    fmt::print("{} of {} files valid\n", args.files.size() - invalid, args.files.size());
  }
  return invalid == 0 ? 0 : 1;
}

struct GenerateArgs {
  sim::GeneratorOptions options;
  std::string out;
};

int RunGenerate(const GenerateArgs& args) {
  const core::Result<core::Scene> scene = sim::GenerateScene(args.options);
  if (!scene.ok()) {
    fmt::print(stderr, "guidefleet scene generate: {}\n", scene.message());
    return 1;
  }
  const std::string json = sim::WriteSceneJson(*scene);
  if (args.out.empty()) {
    fmt::print("{}", json);
    return 0;
  }
  std::ofstream out(args.out, std::ios::binary);
  out << json;
  out.close();
  if (!out) {
    fmt::print(stderr, "guidefleet scene generate: cannot write {}\n", args.out);
    return 1;
  }
  fmt::print(stderr, "wrote {}: {} objects ({} boxes), seed {}\n", args.out, scene->objects.size(),
             args.options.boxes, args.options.seed);
  return 0;
}

struct RenderArgs {
  std::string scene;
  std::string out;
  int width_px = 720;
};

int RunRender(const RenderArgs& args) {
  const core::Result<core::Scene> scene = sim::LoadSceneSpec(args.scene);
  if (!scene.ok()) {
    fmt::print(stderr, "{}\n", scene.message());
    return 1;
  }
  const std::string out = args.out.empty() ? scene->name + ".svg" : args.out;
  sim::RenderOptions options;
  options.width_px = args.width_px;
  if (const core::Status written = sim::WriteSceneImage(*scene, options, out); !written.ok()) {
    fmt::print(stderr, "guidefleet scene render: {}\n", written.message());
    return 1;
  }
  fmt::print("wrote {}\n", out);
  return 0;
}

}  // namespace

void RegisterSceneCommands(CLI::App& root, int& exit_code) {
  CLI::App* scene =
      root.add_subcommand("scene", "Check, generate and render scene files (docs/scene-format.md)");
  scene->require_subcommand(1);

  auto check_args = std::make_shared<CheckArgs>();
  CLI::App* check = scene->add_subcommand("check",
                                          "Validate scene files. Prints every problem as FILE: "
                                          "JSON-PATH: MESSAGE; exits 0 only when every "
                                          "file is valid");
  check->add_option("files", check_args->files, "Scene files (JSON)")->required();
  check->add_flag("-q,--quiet", check_args->quiet, "Print only the problems");
  check->callback([check_args, &exit_code] { exit_code = RunCheck(*check_args); });

  auto gen_args = std::make_shared<GenerateArgs>();
  CLI::App* generate = scene->add_subcommand(
      "generate",
      "Generate a random scene like the paper's: the goal at the back, the other objects packed in "
      "the back of the shelf. The same seed gives the same file");
  generate
      ->add_option("--seed", gen_args->options.seed, "Random seed (recorded in the scene's source)")
      ->required();
  generate
      ->add_option("--objects", gen_args->options.objects, "Number of objects, the goal included")
      ->check(CLI::Range(1, 200))
      ->capture_default_str();
  generate
      ->add_option("--boxes", gen_args->options.boxes, "How many of the non-goal objects are boxes")
      ->check(CLI::Range(0, 199))
      ->capture_default_str();
  generate
      ->add_option("--depth", gen_args->options.depth_m,
                   "Depth of the back part the objects fill (m)")
      ->check(CLI::Range(0.05, 10.0))
      ->capture_default_str();
  generate->add_option("-o,--out", gen_args->out, "Write to this file instead of standard output");
  generate->callback([gen_args, &exit_code] { exit_code = RunGenerate(*gen_args); });

  auto render_args = std::make_shared<RenderArgs>();
  CLI::App* render = scene->add_subcommand(
      "render",
      "Draw a scene from above: walls, objects with names, the goal in green, the gripper");
  render
      ->add_option("scene", render_args->scene,
                   "Scene file, or builtin:paper-s1 ... builtin:paper-s10")
      ->required();
  render->add_option("-o,--out", render_args->out,
                     "Output picture, .svg or .png (default: NAME.svg)");
  render->add_option("--width", render_args->width_px, "Picture width in pixels")
      ->check(CLI::Range(100, 8000))
      ->capture_default_str();
  render->callback([render_args, &exit_code] { exit_code = RunRender(*render_args); });
}

}  // namespace gf::cli
