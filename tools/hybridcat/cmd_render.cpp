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
#include "hybridcat/render/table_scene.h"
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
  int min_objects = 1;
  int max_objects = 0;  ///< 0: one object per picture; otherwise tables of several
};

Status writeImage(const std::filesystem::path& path, const cv::Mat& image) {
  if (!cv::imwrite(path.string(), image)) {
    return Error{ErrorCode::IoError, path.string() + ": cannot write"};
  }
  return Ok{};
}

// Tables of several objects: a picture per table, a mask per object, a row per object.
Result<std::vector<io::RenderedLabelRow>> renderTables(const RenderOptions& o,
                                                       const render::SceneOptions& scene,
                                                       const std::filesystem::path& directory) {
  render::TableSceneOptions table;
  table.scene.width = scene.width;
  table.scene.height = scene.height;
  table.scene.hard_case_rate = scene.hard_case_rate;
  table.scene.palette = scene.palette;
  table.min_objects = o.min_objects;
  table.max_objects = o.max_objects;
  table.with_other = o.other;
  if (auto error = table.validate()) return *error;
  std::vector<io::RenderedLabelRow> rows;
  Progress progress("render", !o.quiet);
  for (std::size_t i = 0; i < o.count; ++i) {
    const render::TableSceneSpec spec = render::tableDatasetScene(o.seed, i, table);
    const render::RenderedObjects rendered = render::renderTableScene(spec);
    std::ostringstream stem;
    stem << "table_" << std::setw(5) << std::setfill('0') << i;
    const std::string file = stem.str() + ".png";
    if (auto written = writeImage(directory / file, rendered.image); !written) {
      return written.error();
    }
    for (std::size_t k = 0; k < spec.objects.size(); ++k) {
      const render::SceneSpec& object = spec.objects[k];
      io::RenderedLabelRow row;
      row.label.file = file;
      row.label.color = render::toString(object.color);
      row.label.shape = render::shapeClassOf(object.kind);
      row.label.mask = stem.str() + "_mask" + std::to_string(k + 1) + ".png";
      row.object = render::toString(object.kind);
      row.color_range = object.color_range;
      row.background = render::toString(spec.table.background);
      row.elongated = object.elongated;
      row.placement = render::toString(spec.placements[k]);
      if (auto written = writeImage(directory / row.label.mask, rendered.masks[k]); !written) {
        return written.error();
      }
      rows.push_back(std::move(row));
    }
    progress(i + 1, o.count);
  }
  return rows;
}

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
  if (o.max_objects > 0) {
    auto tables = renderTables(o, scene, directory);
    if (!tables) return reportError(tables.error());
    rows = std::move(*tables);
  }
  Progress progress("render", !o.quiet && o.max_objects == 0);
  for (std::size_t i = 0; i < o.count && o.max_objects == 0; ++i) {
    const render::SceneSpec spec = render::datasetScene(o.seed, i, scene, o.other);
    const render::RenderedScene rendered = render::renderScene(spec);
    std::ostringstream stem;
    stem << "scene_" << std::setw(5) << std::setfill('0') << i;
    io::RenderedLabelRow row;
    row.label.file = stem.str() + ".png";
    if (auto written = writeImage(directory / row.label.file, rendered.image); !written) {
      return reportError(written.error());
    }
    row.label.color = render::toString(spec.color);
    row.label.shape = render::shapeClassOf(spec.kind);
    row.object = render::toString(spec.kind);
    row.color_range = spec.color_range;
    row.background = render::toString(spec.background);
    row.elongated = spec.elongated;
    if (o.masks) {
      row.label.mask = stem.str() + "_mask.png";
      if (auto written = writeImage(directory / row.label.mask, rendered.mask); !written) {
        return reportError(written.error());
      }
    }
    rows.push_back(std::move(row));
    progress(i + 1, o.count);
  }
  const std::string labels_path = (directory / "labels.csv").string();
  std::ofstream labels(labels_path);
  const Provenance provenance =
      makeProvenance("hybridcat-render-labels", 1, "palette " + o.palette, o.seed);
  const bool masks = o.masks || o.max_objects > 0;
  if (auto written = io::writeRenderedLabelsCsv(labels, rows, masks, provenance, labels_path);
      !written) {
    return reportError(written.error());
  }
  std::cout << "wrote " << o.count << " images";
  if (o.max_objects > 0) std::cout << " of " << rows.size() << " objects";
  std::cout << " and labels.csv to " << o.output << "\n";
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
  command
      ->add_option("--max-objects", o->max_objects,
                   "render tables of several objects (apart, touching, partly hidden), up to "
                   "this many (<= 16): a row per object with its visible mask and placement "
                   "(scene-eval --labels measures them; perception-eval takes one object a "
                   "picture)")
      ->check(CLI::Range(1, 16));
  command->add_option("--min-objects", o->min_objects, "with --max-objects: fewest per table")
      ->capture_default_str()
      ->check(CLI::Range(1, 16))
      ->needs("--max-objects");
  command->add_flag("--quiet,-q", o->quiet, "no progress on stderr");
  command->callback([o, &runner] { runner = [o] { return runRenderCommand(*o); }; });
}

}  // namespace hybridcat::cli
