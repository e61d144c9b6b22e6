// hybridcat perception-eval: the paper's classification tables, P(Y=c|X=c) and P(X=c|Y=c), with
// counts and confusion matrices, on held-out renders or on labeled photographs.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "commands.h"
#include "hybridcat/eval/perception/cross_validation.h"
#include "hybridcat/eval/perception/evaluation.h"
#include "hybridcat/eval/perception/evaluation_json.h"
#include "hybridcat/eval/perception/feature_neighbours.h"
#include "hybridcat/eval/perception/open_set.h"
#include "hybridcat/io/provenance_json.h"
#include "hybridcat/render/dataset.h"
#include "perception_flags.h"
#include "text_table.h"

namespace hybridcat::cli {
namespace {

struct PerceptionEvalOptions {
  std::string labels;
  std::size_t count = 800;
  std::uint64_t seed = render::kHeldOutSeed;
  bool other = false;
  std::string palette{render::toString(render::SceneOptions{}.palette)};
  bool palette_given = false;
  std::string color_inputs{vision::toString(vision::ColorInputs::AB)};
  PerceptionFlags perception;
  std::size_t cross_validate = 0;  ///< folds; 0: evaluate the given models
  std::size_t neighbours = 0;      ///< k of the nearest-pictures comparison; 0: none
  std::size_t photo_weight = eval::perception::PerceptionTrainingOptions{}.photo_weight;
  std::size_t training_scenes = eval::perception::PerceptionTrainingOptions{}.scenes;
  std::size_t threads = 0;
  bool json = false;
  bool quiet = false;
};

// P(Y=c|X=c) and P(X=c|Y=c) of class c, with their counts.
std::pair<std::string, std::string> classCells(const eval::perception::ConfusionMatrix& m,
                                               std::size_t c) {
  return {shareCell(m.counts()[c][c], m.support(c)), shareCell(m.counts()[c][c], m.answered(c))};
}

// The paper's two entries for a class, "-" for a class it does not have.
std::pair<std::string, std::string> paperCells(const std::string& name) {
  const auto paper = eval::perception::paperTableEntry(name);
  if (!paper) return {"-", "-"};
  return {formatNumber(paper->recall, 2), formatNumber(paper->precision, 2)};
}

void printTable(std::ostream& out,
                const std::string& feature,
                const eval::perception::ConfusionMatrix& m) {
  TextTable table({feature, "P(Y=c|X=c)", "P(X=c|Y=c)", "paper P(Y|X)", "paper P(X|Y)"});
  for (std::size_t c = 0; c < m.classes().size(); ++c) {
    const auto [recall, precision] = classCells(m, c);
    const auto [paper_recall, paper_precision] = paperCells(m.classes()[c]);
    table.addRow({m.classes()[c], recall, precision, paper_recall, paper_precision});
  }
  table.print(out);
  out << "accuracy " << formatNumber(m.accuracy(), 4) << " over " << m.total() << " objects\n\n";

  std::vector<std::string> header{"true \\ answer"};
  for (const std::string& name : m.classes()) header.push_back(name);
  header.push_back("none");
  TextTable confusion(header);
  auto add = [&](const std::string& name, const std::vector<std::size_t>& row) {
    std::vector<std::string> cells{name};
    for (std::size_t n : row) cells.push_back(std::to_string(n));
    confusion.addRow(std::move(cells));
  };
  for (std::size_t c = 0; c < m.classes().size(); ++c) add(m.classes()[c], m.counts()[c]);
  for (const auto& [name, row] : m.unknown()) add(name + " (unknown)", row);
  confusion.print(out);
  out << "\n";
}

// The open-set trade-off: what answering "unknown" above each novelty limit keeps and rejects,
// then per color at the perception's own limit.
void printOpenSet(std::ostream& out,
                  const eval::perception::PerceptionEvaluation& evaluation,
                  double limit) {
  out << "unknown colors: an object is called unknown when its color novelty is above the "
         "limit (--unknown-above, now "
      << formatNumber(limit, 2) << ")\n";
  TextTable curve({"limit", "known colors answered right", "known called unknown",
                   "other colors called unknown"});
  const std::vector<double> limits = eval::perception::defaultOpenSetLimits();
  for (const auto& point :
       eval::perception::openSetCurve(evaluation.answers, evaluation.color.classes(), limits)) {
    curve.addRow({formatNumber(point.limit, 2), shareCell(point.known_correct, point.known),
                  shareCell(point.known_unknown, point.known),
                  shareCell(point.others_unknown, point.others)});
  }
  curve.print(out);
  out << "\n";
  TextTable colors({"color", "objects", "called unknown"});
  for (const auto& group :
       eval::perception::unknownByColor(evaluation.answers, evaluation.color.classes(), limit)) {
    colors.addRow({group.color + (group.known ? "" : " (unknown)"), std::to_string(group.objects),
                   shareCell(group.called_unknown, group.objects)});
  }
  colors.print(out);
  out << "\n";
}

// The first ten images without an answer, with the reason.
void printFailures(std::ostream& out, const std::vector<Error>& failures) {
  for (std::size_t i = 0; i < std::min<std::size_t>(failures.size(), 10); ++i) {
    out << "no answer: " << failures[i].message << "\n";
  }
}

// Images whose known color or shape was read as another class, so they can be looked at; the
// JSON lists every image's answers.
void printMisreads(std::ostream& out, const eval::perception::PerceptionEvaluation& evaluation) {
  constexpr std::size_t kShown = 50;
  std::size_t misread = 0;
  for (const eval::perception::ImageAnswer& answer : evaluation.answers) {
    if (answer.color_answer.empty()) continue;  // no answer at all: listed as such
    std::string what;
    if (answer.colorMisread(evaluation.color)) {
      what += "color " + answer.color + " read as " + answer.color_answer;
    }
    if (answer.shapeMisread(evaluation.shape)) {
      if (!what.empty()) what += ", ";
      what += "shape " + answer.shape + " read as " + answer.shape_answer;
    }
    if (what.empty()) continue;
    if (++misread <= kShown) out << "misread: " << answer.name << ": " << what << "\n";
  }
  if (misread > kShown) {
    out << "misread: " << misread - kShown << " more (--json lists every image's answers)\n";
  }
}

// One feature's table under two ways of answering (e.g. renders only and with photos) next to
// the paper's.
struct Answerer {
  std::string name;
  const eval::perception::ConfusionMatrix* matrix;
};

void printComparison(std::ostream& out,
                     const std::string& feature,
                     const Answerer& first,
                     const Answerer& second) {
  TextTable table({feature, first.name + " P(Y=c|X=c)", "P(X=c|Y=c)", second.name + " P(Y=c|X=c)",
                   "P(X=c|Y=c)", "paper P(Y|X)", "paper P(X|Y)"});
  const std::vector<std::string>& classes = second.matrix->classes();
  for (std::size_t c = 0; c < classes.size(); ++c) {
    const auto [first_recall, first_precision] = classCells(*first.matrix, c);
    const auto [recall, precision] = classCells(*second.matrix, c);
    const auto [paper_recall, paper_precision] = paperCells(classes[c]);
    table.addRow({classes[c], first_recall, first_precision, recall, precision, paper_recall,
                  paper_precision});
  }
  table.print(out);
  out << "accuracy " << formatNumber(first.matrix->accuracy(), 4) << " " << first.name << ", "
      << formatNumber(second.matrix->accuracy(), 4) << " " << second.name << ", over "
      << second.matrix->total() << " objects\n\n";
}

int runCrossValidation(const PerceptionEvalOptions& o, const std::vector<io::LabelRow>& rows) {
  auto perception = o.perception.options();
  if (!perception) return reportError(perception.error());
  auto palette = resolvePalette(o.palette);
  if (!palette) return reportError(palette.error());
  eval::perception::CrossValidationOptions options;
  options.folds = o.cross_validate;
  options.perception = *perception;
  options.training.scene.palette = *palette;
  auto color_inputs = resolveColorInputs(o.color_inputs);
  if (!color_inputs) return reportError(color_inputs.error());
  options.training.color_inputs = *color_inputs;
  options.training.segmentation = perception->segmentation;
  options.training.photo_weight = o.photo_weight;
  options.training.scenes = o.training_scenes;
  options.training.threads = o.threads;
  std::string stage_shown;
  std::optional<Progress> progress;
  auto report = [&](std::string_view stage, std::size_t done, std::size_t total) {
    if (stage != stage_shown) {
      stage_shown = std::string(stage);
      progress.emplace(stage_shown, !o.quiet);
    }
    (*progress)(done, total);
  };
  auto result = eval::perception::crossValidatePerception(rows, options, report);
  if (!result) return reportError(result.error());
  for (const Error& left_out : result->photos_left_out) {
    std::cerr << "hybridcat: warning: " << left_out.message << "\n";
  }
  if (o.json) {
    const eval::perception::EvaluatedImages images{o.perception.mode, o.labels, std::nullopt,
                                                   o.palette};
    nlohmann::json out =
        eval::perception::crossValidationDocument(*result, options, images, rows.size());
    out["provenance"] = io::provenanceToJson(makeProvenance(
        "hybridcat-perception-eval", 1, o.perception.mode + " segmentation, cross-validated"));
    std::cout << out.dump(2) << "\n";
    return kExitOk;
  }
  std::cout << "perception (" << o.perception.mode << " segmentation) on " << rows.size()
            << " labeled images of " << o.labels << ", cross-validated in " << result->folds
            << " folds of " << result->groups << " objects\neach fold trains on "
            << options.training.scenes << " renders (palette " << o.palette << ", color inputs "
            << o.color_inputs << ") and the other folds' photographs, each weighted "
            << o.photo_weight << "; renders only: the same training without photographs\n";
  std::cout << result->with_photos.failures.size() << " without an answer\n\n";
  printComparison(std::cout, "color", {"renders only", &result->renders_only.color},
                  {"with photos", &result->with_photos.color});
  printComparison(std::cout, "shape", {"renders only", &result->renders_only.shape},
                  {"with photos", &result->with_photos.shape});
  std::cout << "with photos:\n";
  printTable(std::cout, "color", result->with_photos.color);
  printTable(std::cout, "shape", result->with_photos.shape);
  std::cout << "renders only, ";
  printOpenSet(std::cout, result->renders_only, perception->unknown_above);
  std::cout << "with photos, ";
  printOpenSet(std::cout, result->with_photos, perception->unknown_above);
  printFailures(std::cout, result->with_photos.failures);
  printMisreads(std::cout, result->with_photos);
  return kExitOk;
}

int runPerceptionEvalCommand(const PerceptionEvalOptions& o) {
  if (!o.labels.empty() && o.cross_validate == 0 && o.palette_given) {
    return reportError({ErrorCode::InvalidArgument,
                        "--palette describes renders: with --labels it needs --cross-validate, "
                        "whose training renders it chooses"});
  }
  if (o.cross_validate > 0) {
    auto rows = io::readLabelsCsv(o.labels);
    if (!rows) return reportError(rows.error());
    return runCrossValidation(o, *rows);
  }
  auto perception = o.perception.resolve();
  if (!perception) return reportError(perception.error());
  eval::perception::LabeledImageSource source;
  std::size_t count = o.count;
  std::string description;
  std::vector<io::LabelRow> rows;
  if (!o.labels.empty()) {
    auto read = io::readLabelsCsv(o.labels);
    if (!read) return reportError(read.error());
    rows = std::move(*read);
    // A picture of several objects is a table, which one answer per picture cannot measure.
    std::map<std::string, std::size_t> rows_of;
    for (const io::LabelRow& row : rows) {
      if (++rows_of[row.file] == 2) {
        return reportError({ErrorCode::InvalidInput,
                            o.labels + ": " + row.file +
                                " has several rows, one per object of a table: perception-eval "
                                "takes one object a picture; hybridcat scene-eval --labels " +
                                o.labels + " measures tables"});
      }
    }
    count = rows.size();
    description = std::to_string(count) + " labeled images of " + o.labels;
    source = eval::perception::labeledFiles(rows);
  } else {
    auto palette = resolvePalette(o.palette);
    if (!palette) return reportError(palette.error());
    render::SceneOptions scene;
    scene.palette = *palette;
    source = eval::perception::renderedImages(o.seed, scene, o.other);
    description = std::to_string(count) + " held-out renders (seed " + std::to_string(o.seed) +
                  ", palette " + o.palette + ")";
  }
  Progress progress("perceive", !o.quiet);
  const eval::perception::PerceptionEvaluation result = eval::perception::evaluatePerception(
      *perception, count, source, o.threads, std::ref(progress));
  std::optional<eval::perception::PerceptionEvaluation> neighbours;
  if (o.neighbours > 0) {
    auto by_neighbours = eval::perception::classifyByNeighbours(result, rows, o.neighbours);
    if (!by_neighbours) return reportError(by_neighbours.error());
    neighbours = std::move(*by_neighbours);
  }
  const auto overlap = eval::perception::summariseMaskOverlap(result.mask_iou);
  if (o.json) {
    const bool renders = o.labels.empty();
    const eval::perception::EvaluatedImages images{
        o.perception.mode, renders ? "renders" : o.labels,
        renders ? std::optional<std::uint64_t>(o.seed) : std::nullopt,
        renders ? o.palette : std::string(), o.neighbours};
    nlohmann::json out = eval::perception::evaluationDocument(result, *perception, images,
                                                              neighbours ? &*neighbours : nullptr);
    out["provenance"] = io::provenanceToJson(makeProvenance(
        "hybridcat-perception-eval", 1, o.perception.mode + " segmentation", images.seed));
    std::cout << out.dump(2) << "\n";
    return kExitOk;
  }
  std::cout << "perception (" << o.perception.mode << " segmentation) on " << description << ": "
            << result.failures.size() << " without an answer";
  if (result.competing > 0) std::cout << ", " << result.competing << " with competing regions";
  std::cout << "\n";
  for (const vision::FeatureChannel& channel : perception->channels()) {
    const std::string& provenance = channel.classifier.provenance();
    std::cout << channel.classifier.feature() << " model: "
              << (provenance.empty() ? "(its file does not say how it was trained)" : provenance)
              << "\n";
  }
  if (overlap) {
    std::cout << "segmentation overlap with the true mask (IoU): median "
              << formatNumber(overlap->median, 3) << ", 10th percentile "
              << formatNumber(overlap->p10, 3) << ", "
              << formatNumber(100.0 * overlap->share_at_least_0_9, 1) << "% at least 0.9\n";
  }
  std::cout << "\n";
  printTable(std::cout, "color", result.color);
  printTable(std::cout, "shape", result.shape);
  if (perception->channels().front().classifier.novelty() != nullptr) {
    printOpenSet(std::cout, result, perception->options().unknown_above);
  }
  if (neighbours) {
    std::cout << "the features alone: each picture called what most of its " << o.neighbours
              << " nearest pictures of other objects are labeled\n";
    printComparison(std::cout, "color", {"networks", &result.color},
                    {"neighbours", &neighbours->color});
    printComparison(std::cout, "shape", {"networks", &result.shape},
                    {"neighbours", &neighbours->shape});
  }
  printFailures(std::cout, result.failures);
  printMisreads(std::cout, result);
  return kExitOk;
}

}  // namespace

void addPerceptionEvalCommand(CLI::App& app, Runner& runner) {
  auto o = std::make_shared<PerceptionEvalOptions>();
  auto* command = app.add_subcommand(
      "perception-eval",
      "The paper's classification tables (P(Y=c|X=c), P(X=c|Y=c)) and confusion matrices, on "
      "held-out renders or on a labels file of photographs");
  auto* labels =
      command->add_option("--labels", o->labels,
                          "CSV with header file,color,shape (other columns ignored; paths "
                          "relative to the file); colors outside the four classes get their "
                          "own row");
  // The options that describe held-out renders are refused with --labels rather than ignored.
  command->add_option("--count,-n", o->count, "held-out renders to evaluate (without --labels)")
      ->capture_default_str()
      ->excludes(labels);
  command->add_option("--seed", o->seed, "seed of the held-out renders (without --labels)")
      ->check(within64Bits())
      ->capture_default_str()
      ->excludes(labels);
  command->add_flag("--other", o->other, "include renders of unknown colors (without --labels)")
      ->excludes(labels);
  addPaletteOption(*command, o->palette);
  command->get_option("--palette")->each([o](const std::string&) { o->palette_given = true; });
  addPerceptionFlags(*command, o->perception);
  auto* cross_validate =
      command
          ->add_option("--cross-validate", o->cross_validate,
                       "with --labels: K-fold cross-validation of training on the photographs "
                       "next to the renders (an optional column group keeps the pictures of "
                       "one object in one fold); prints it next to training on renders alone")
          ->check(CLI::Range(std::size_t{2}, std::size_t{1000}));
  command
      ->add_option("--neighbours", o->neighbours,
                   "with --labels: also call every picture what most of its K nearest pictures "
                   "of other objects (by group) are labeled, by the networks' own inputs: how "
                   "well the features alone separate the labels")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000}))
      ->needs(labels)
      ->excludes(cross_validate);
  addPhotoWeightOption(*command, o->photo_weight, "with --cross-validate: ")->needs(cross_validate);
  command
      ->add_option("--training-scenes", o->training_scenes,
                   "with --cross-validate: renders each fold trains on (as hybridcat train "
                   "--scenes)")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{16}, std::size_t{1000000}))
      ->needs(cross_validate);
  addColorInputsOption(*command, o->color_inputs, "with --cross-validate: ");
  command->get_option("--color-inputs")->needs(cross_validate);
  cross_validate->needs(labels);
  cross_validate->excludes(command->get_option("--models"));
  command->add_option("--threads", o->threads, "threads (0: all cores)")->capture_default_str();
  command->add_flag("--json", o->json,
                    "print JSON: color and shape, each with accuracy and per "
                    "class recall, precision and support, and every image's answers");
  command->add_flag("--quiet,-q", o->quiet, "no progress on stderr");
  command->callback([o, &runner] { runner = [o] { return runPerceptionEvalCommand(*o); }; });
}

}  // namespace hybridcat::cli
