// hybridcat render: writes labeled procedural images of the sorting scenario's objects, the
// training and test material of perception.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "cli_support.h"
#include "commands.h"
#include "hybridcat/io/labels_csv.h"
#include "hybridcat/render/dataset.h"
#include "perception_flags.h"

namespace hybridcat::cli {
namespace {

struct RenderOptions {
  std::string output;
  std::size_t count = 32;
  std::uint64_t seed = render::kHeldOutSeed;
  int width = 640;
  int height = 480;
  double hard_rate = 0.3;
  std::string palette{render::toString(render::SceneOptions{}.palette)};
  bool other = false;
  bool masks = false;
  bool quiet = false;
};

int runRenderCommand(const RenderOptions& o) {
  render::SceneOptions scene;
  scene.width = o.width;
  scene.height = o.height;
  scene.hard_case_rate = o.hard_rate;
  auto palette = resolvePalette(o.palette);
  if (!palette) return reportError(palette.error());
  scene.palette = *palette;
  if (auto error = scene.validate()) return reportError(*error);
  if (auto error = createOutputDirectory(o.output)) return reportError(*error);
  const std::filesystem::path directory(o.output);
  std::vector<io::RenderedLabelRow> rows;
  Progress progress("render", !o.quiet);
  for (std::size_t i = 0; i < o.count; ++i) {
    const render::SceneSpec spec = render::datasetScene(o.seed, i, scene, o.other);
    const render::RenderedScene rendered = render::renderScene(spec);
    std::ostringstream stem;
    stem << "scene_" << std::setw(5) << std::setfill('0') << i;
    io::RenderedLabelRow row;
    row.label.file = stem.str() + ".png";
    if (!cv::imwrite((directory / row.label.file).string(), rendered.image)) {
      return reportError(
          {ErrorCode::IoError, (directory / row.label.file).string() + ": cannot write"});
    }
    row.label.color = render::toString(spec.color);
    row.label.shape = render::shapeClassOf(spec.kind);
    row.object = render::toString(spec.kind);
    row.color_range = spec.color_range;
    row.background = render::toString(spec.background);
    row.elongated = spec.elongated;
    if (o.masks) {
      row.label.mask = stem.str() + "_mask.png";
      if (!cv::imwrite((directory / row.label.mask).string(), rendered.mask)) {
        return reportError(
            {ErrorCode::IoError, (directory / row.label.mask).string() + ": cannot write"});
      }
    }
    rows.push_back(std::move(row));
    progress(i + 1, o.count);
  }
  const std::string labels_path = (directory / "labels.csv").string();
  std::ofstream labels(labels_path);
  const Provenance provenance =
      makeProvenance("hybridcat-render-labels", 1, "palette " + o.palette, o.seed);
  if (auto written = io::writeRenderedLabelsCsv(labels, rows, o.masks, provenance, labels_path);
      !written) {
    return reportError(written.error());
  }
  std::cout << "wrote " << o.count << " images and labels.csv to " << o.output << "\n";
  return kExitOk;
}

}  // namespace

void addRenderCommand(CLI::App& app, Runner& runner) {
  auto o = std::make_shared<RenderOptions>();
  auto* command = app.add_subcommand(
      "render",
      "Write labeled procedural images (apples, balls, blocks, boxes in red, green, yellow, "
      "brown) under varied light, pose and background, with labels.csv for perception-eval");
  command->add_option("--out,-o", o->output, "directory to write")->required();
  command->add_option("--count,-n", o->count, "number of images")->capture_default_str();
  command->add_option("--seed", o->seed, "seed of the scenes")
      ->check(within64Bits())
      ->capture_default_str();
  command->add_option("--width", o->width, "image width in pixels")->capture_default_str();
  command->add_option("--height", o->height, "image height in pixels")->capture_default_str();
  command
      ->add_option("--hard-rate", o->hard_rate,
                   "fraction of hard cases (ovals; hard colors with --palette ranges)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  addPaletteOption(*command, o->palette);
  command->add_flag("--other", o->other, "also render objects of unknown colors (label 'other')");
  command->add_flag("--masks", o->masks, "also write the true object masks (column 'mask')");
  command->add_flag("--quiet,-q", o->quiet, "no progress on stderr");
  command->callback([o, &runner] { runner = [o] { return runRenderCommand(*o); }; });
}

}  // namespace hybridcat::cli
