// hybridcat kb: look into a knowledge store, export and import it, draw its graph.

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli_support.h"
#include "commands.h"
#include "hybridcat/io/graph_drawing.h"
#include "hybridcat/io/knowledge_dot.h"
#include "hybridcat/io/knowledge_json.h"
#include "hybridcat/io/knowledge_store.h"
#include "hybridcat/io/provenance_json.h"
#include "hybridcat/knowledge/task_transfer.h"
#include "hybridcat/knowledge/weights.h"
#include "text_table.h"

namespace hybridcat::cli {
namespace {

using namespace knowledge;

struct KbOptions {
  std::string kb;
  std::string task;  // of the file; empty: its first
  bool json = false;
  std::string output;
  std::string input;
  double min_similarity = 0.0;
  // new-task
  std::string name;
  std::vector<std::string> actions;
  std::string categories{toString(TransferOptions{}.categories)};
  std::string weights{toString(TransferOptions{}.weights)};
  std::uint64_t seed = 1;
  bool from_nothing = false;
};

std::string experienceText(const Category& c, const ActionSet& actions) {
  std::string text;
  for (ActionId a = 0; a < c.experiences.size(); ++a) {
    if (c.experiences[a] == Experience::None) continue;
    text += (text.empty() ? "" : ", ") + actions.name(a) + " " +
            std::string(toString(c.experiences[a]));
    // A graded reward's mean (D53), where it says more than the sign.
    if (a < c.rewarded.size() && c.rewarded[a] > 0 && std::abs(c.estimates[a]) != 1.0) {
      text += " (mean " + formatNumber(c.estimates[a], 2) + " of " + std::to_string(c.rewarded[a]) +
              ")";
    }
  }
  return text;
}

std::string vectorsText(const std::vector<IntervalVector>& vectors, std::int64_t objects) {
  std::string text;
  for (const IntervalVector& v : vectors) {
    if (!text.empty()) text += " | ";
    text += '[';
    for (std::size_t k = 0; k < v.bounds.size(); ++k) {
      if (k > 0) text += ' ';
      text += formatNumber(v.bounds[k].lower, 2);
      if (v.bounds[k].upper != v.bounds[k].lower) {
        text += '-';
        text += formatNumber(v.bounds[k].upper, 2);
      }
    }
    text += "] ";
    text += std::to_string(v.count);
    text += '/';
    text += std::to_string(objects);
  }
  return text;
}

// Which vectors went together (fit_test = joint-first): per joint the position of each
// feature's vector in the columns before, and its objects.
std::string jointsText(const Category& c) {
  if (c.joints.size() < 2) return "-";
  std::string text;
  for (const JointVector& joint : c.joints) {
    if (!text.empty()) text += " | ";
    for (std::size_t f = 0; f < joint.vectors.size(); ++f) {
      if (f > 0) text += '+';
      text += std::to_string(joint.vectors[f] + 1);
    }
    text += ' ' + std::to_string(joint.count);
  }
  return text;
}

int show(const KbOptions& o) {
  auto store = io::KnowledgeStore::open(o.kb, io::StoreAccess::ReadOnly, {}, o.task);
  if (!store) return reportError(store.error());
  auto learner = store->learner();
  if (!learner) return reportError(learner.error());
  const auto ids = learner->categoryIds();
  const auto names = weightNames(learner->schema());
  if (o.json) {
    nlohmann::json document = io::knowledgeDocument(*learner, store->episodeCount());
    document["task"] = store->task();
    document["provenance"] =
        io::provenanceToJson(makeProvenance(io::kKnowledgeFormat, io::kKnowledgeVersion));
    std::cout << document.dump(2) << '\n';
    return kExitOk;
  }
  auto tasks = store->tasks();
  if (!tasks) return reportError(tasks.error());
  std::cout << o.kb;
  if (tasks->size() > 1) std::cout << ", task " << store->task() << " (of " << tasks->size() << ")";
  std::cout << ": " << store->episodeCount() << " episodes, " << ids.size() << " categories, "
            << learner->schema().describe() << "\nweights:";
  for (std::size_t i = 0; i < names.size(); ++i) {
    std::cout << ' ' << names[i] << ' ' << formatNumber(learner->weights()[i], 3);
  }
  std::cout << "\n\n";
  std::vector<std::string> header{"category", "objects"};
  for (const auto& f : learner->schema().features()) header.push_back(f.name);
  // Shown where some category holds objects whose vectors went together in more than one way.
  const bool together = std::any_of(ids.begin(), ids.end(), [&](CategoryId id) {
    return learner->findCategory(id)->joints.size() > 1;
  });
  if (together) header.emplace_back("together");
  header.emplace_back("experiences");
  TextTable categories(header);
  for (CategoryId id : ids) {
    const Category& c = *learner->findCategory(id);
    std::vector<std::string> row{std::to_string(id), std::to_string(c.objects)};
    for (const auto& vectors : c.features) row.push_back(vectorsText(vectors, c.objects));
    if (together) row.push_back(jointsText(c));
    row.push_back(experienceText(c, learner->actions()));
    categories.addRow(row);
  }
  categories.print(std::cout);
  if (together) {
    std::cout << "together: the vectors its objects showed together, by their place in each "
                 "feature's column, and how many\n";
  }
  if (ids.size() > 1) {
    std::cout << "\nsimilarities (normalised equation 1):\n";
    std::vector<std::string> sim_header{""};
    for (CategoryId id : ids) sim_header.push_back(std::to_string(id));
    TextTable similarities(sim_header);
    for (CategoryId a : ids) {
      std::vector<std::string> row{std::to_string(a)};
      for (CategoryId b : ids)
        row.push_back(a == b ? "-" : formatNumber(learner->similarity(a, b), 2));
      similarities.addRow(row);
    }
    similarities.print(std::cout);
  }
  return kExitOk;
}

int exportKnowledge(const KbOptions& o) {
  auto store = io::KnowledgeStore::open(o.kb, io::StoreAccess::ReadOnly, {}, o.task);
  if (!store) return reportError(store.error());
  nlohmann::json knowledge = io::knowledgeToJson(store->currentState());
  knowledge["provenance"] =
      io::provenanceToJson(makeProvenance(io::kKnowledgeFormat, io::kKnowledgeVersion));
  const std::string text = knowledge.dump(2) + "\n";
  if (o.output.empty() || o.output == "-") {
    std::cout << text;
    return kExitOk;
  }
  std::error_code ec;
  if (std::filesystem::equivalent(o.output, o.kb, ec)) {
    return reportError({ErrorCode::InvalidArgument,
                        "-o " + o.output + " is the knowledge store itself; export elsewhere"});
  }
  std::ofstream out(o.output);
  out << text;
  if (!out.flush()) return reportError({ErrorCode::IoError, o.output + ": cannot write"});
  return kExitOk;
}

int importKnowledge(const KbOptions& o) {
  if (auto missing = missingPath(o.input, "file", PathKind::File)) return reportError(*missing);
  std::ifstream in(o.input);
  if (!in) return reportError({ErrorCode::IoError, o.input + ": cannot open"});
  std::ostringstream text;
  text << in.rdbuf();
  auto state = io::parseKnowledge(text.str(), o.input);
  if (!state) return reportError(state.error());
  if (auto learner = Learner::fromState(*state); !learner) {
    return reportError({learner.error().code, o.input + ": " + learner.error().message});
  }
  if (access(o.kb.c_str(), F_OK) == 0) {
    auto listed = io::KnowledgeStore::open(o.kb, io::StoreAccess::ReadOnly);
    if (!listed) return reportError(listed.error());
    auto tasks = listed->tasks();
    if (!tasks) return reportError(tasks.error());
    const bool held =
        o.task.empty() || std::any_of(tasks->begin(), tasks->end(),
                                      [&o](const io::TaskSummary& t) { return t.name == o.task; });
    auto store = io::KnowledgeStore::open(o.kb, io::StoreAccess::ReadWrite, {},
                                          held ? o.task : std::string());
    if (!store) return reportError(store.error());
    if (!held) {
      // A task the file does not hold yet: the export becomes one (a task carried over from
      // another file), beside the others.
      if (auto added = store->addTask(o.task, *state); !added) return reportError(added.error());
      std::cout << "added task " << o.task << " to " << o.kb << " from " << o.input << '\n';
      return kExitOk;
    }
    if (auto status = store->replaceState(*state); !status) return reportError(status.error());
    std::cout << "replaced the knowledge of " << o.kb;
    if (tasks->size() > 1) std::cout << " (task " << store->task() << ")";
    std::cout << " by " << o.input << '\n';
  } else {
    auto store = io::KnowledgeStore::create(o.kb, *state, o.task.empty() ? io::kFirstTask : o.task);
    if (!store) return reportError(store.error());
    std::cout << "created " << o.kb << " from " << o.input << '\n';
  }
  return kExitOk;
}

int history(const KbOptions& o) {
  auto store = io::KnowledgeStore::open(o.kb, io::StoreAccess::ReadOnly, {}, o.task);
  if (!store) return reportError(store.error());
  auto episodes = store->episodes();
  if (!episodes) return reportError(episodes.error());
  const ActionSet& actions = store->initialState().actions;
  if (o.json) {
    std::cout << io::historyDocument(*episodes, actions).dump(2) << '\n';
    return kExitOk;
  }
  TextTable table({"episode", "time", "source", "category", "rule", "action", "reward", "events"});
  for (const auto& e : *episodes) {
    std::string events;
    for (const Event& ev : e.events) {
      if (ev.kind == Event::Kind::Assigned || ev.kind == Event::Kind::Created) continue;
      events += (events.empty() ? "" : ", ") + std::string(toString(ev.kind));
    }
    table.addRow({std::to_string(e.id), e.time, e.source, std::to_string(e.decision.category),
                  std::string(toString(e.decision.rule)), actions.name(e.performed),
                  formatRewardValue(e.reward), events});
  }
  table.print(std::cout);
  return kExitOk;
}

int graph(const KbOptions& o) {
  auto store = io::KnowledgeStore::open(o.kb, io::StoreAccess::ReadOnly, {}, o.task);
  if (!store) return reportError(store.error());
  auto learner = store->learner();
  if (!learner) return reportError(learner.error());
  const std::filesystem::path out(o.output);
  const std::string extension = out.extension().string();
  if (extension != ".svg" && extension != ".png" && extension != ".dot") {
    return reportError({ErrorCode::InvalidArgument, "-o must end in .svg, .png or .dot"});
  }
  // The categories the log shows fading, drawn apart: what decay forgot.
  std::vector<io::FadedCategory> faded;
  const Status read = store->forEachEpisode(0, [&faded](const io::Episode& episode) -> Status {
    for (const Event& event : episode.events) {
      if (event.kind != Event::Kind::Faded) continue;
      faded.push_back({event.category, static_cast<std::int64_t>(event.amount), event.step});
    }
    return Ok{};
  });
  if (!read) return reportError(read.error());
  auto tasks = store->tasks();
  if (!tasks) return reportError(tasks.error());
  const std::string title = tasks->size() > 1 ? "task " + store->task() : std::string();
  const std::string dot = io::knowledgeDot(*learner, o.min_similarity, faded, title);
  auto drawing =
      extension == ".dot" ? Result<std::string>(dot) : io::drawDot(dot, extension.substr(1));
  if (!drawing) return reportError(drawing.error());
  std::ofstream file(o.output, std::ios::binary);
  file << *drawing;
  if (!file.flush()) return reportError({ErrorCode::IoError, o.output + ": cannot write"});
  std::cout << "wrote " << o.output << '\n';
  return kExitOk;
}

// A second task on the same objects (docs/algorithm.md, D57, D59): a learner that starts from
// the categories of this task, with other actions and no experiences, as a new task of this
// file (--name) or in a new file (-o). Each task keeps its own learner, so the new task's
// rewards never reach this one's knowledge.
int newTask(const KbOptions& o) {
  if (o.name.empty() && o.output.empty()) {
    return reportError({ErrorCode::InvalidArgument,
                        "new-task: --name NAME (a task of this file) or -o NEW (a new file)"});
  }
  auto categories = fromString<TransferCategories>(o.categories);
  if (!categories)
    return reportError({ErrorCode::InvalidArgument, "--categories: " + categories.error().message});
  auto weights = fromString<TransferWeights>(o.weights);
  if (!weights)
    return reportError({ErrorCode::InvalidArgument, "--weights: " + weights.error().message});
  auto actions = ActionSet::create(o.actions);
  if (!actions) {
    return reportError({ErrorCode::InvalidArgument, "--actions: " + actions.error().message});
  }
  const bool into_this_file = o.output.empty();
  auto store = io::KnowledgeStore::open(
      o.kb, into_this_file ? io::StoreAccess::ReadWrite : io::StoreAccess::ReadOnly, {}, o.task);
  if (!store) return reportError(store.error());
  const LearnerState source = store->currentState();
  // From nothing: the features and options of the task it is beside, none of its categories
  // (what `hybridcat transfer` compares a transfer with).
  Result<LearnerState> state = Error{};
  if (o.from_nothing) {
    auto fresh = Learner::create(source.schema, *actions, source.options, o.seed);
    if (!fresh) return reportError(fresh.error());
    state = fresh->state();
  } else {
    state = transferredState(source, *actions, {*categories, *weights}, o.seed);
  }
  if (!state) return reportError(state.error());
  const std::string name = o.name.empty() ? io::kFirstTask : o.name;
  if (into_this_file) {
    if (auto added = store->addTask(name, *state); !added) return reportError(added.error());
    std::cout << "added task " << name << " to " << o.kb;
  } else {
    auto created = io::KnowledgeStore::create(o.output, *state, name);
    if (!created) return reportError(created.error());
    std::cout << "created " << o.output << ": task " << name;
  }
  std::cout << " (" << actions->names().size() << " actions: ";
  for (std::size_t a = 0; a < actions->size(); ++a) {
    std::cout << (a > 0 ? ", " : "") << actions->name(a);
  }
  if (o.from_nothing) {
    std::cout << ") starting from nothing, with the features and options of task " << store->task()
              << '\n';
    return kExitOk;
  }
  std::cout << ") starting from the " << source.categories.size() << " categories of " << o.kb
            << " (task " << store->task() << ") after " << store->episodeCount() << " episodes, as "
            << state->categories.size() << " categories (" << o.categories << ", weights "
            << o.weights << "); no experience taken over\n";
  return kExitOk;
}

// How often a task's learner chose otherwise than the right action, over the episodes whose
// input named it (a stream's correct_action, an answer naming the action).
struct TaskRecord {
  std::int64_t known = 0;
  std::int64_t wrong = 0;
};

Result<TaskRecord> taskRecord(const std::string& kb, const std::string& task) {
  auto store = io::KnowledgeStore::open(kb, io::StoreAccess::ReadOnly, {}, task);
  if (!store) return store.error();
  TaskRecord record;
  const Status read = store->forEachEpisode(0, [&record](const io::Episode& e) -> Status {
    if (!e.correct_action) return Ok{};
    ++record.known;
    if (e.decision.action != *e.correct_action) ++record.wrong;
    return Ok{};
  });
  if (!read) return read.error();
  return record;
}

// The tasks a file holds, each a learner of its own.
int listTasks(const KbOptions& o) {
  auto store = io::KnowledgeStore::open(o.kb, io::StoreAccess::ReadOnly);
  if (!store) return reportError(store.error());
  auto tasks = store->tasks();
  if (!tasks) return reportError(tasks.error());
  std::vector<TaskRecord> records;
  for (const io::TaskSummary& t : *tasks) {
    auto record = taskRecord(o.kb, t.name);
    if (!record) return reportError(record.error());
    records.push_back(*record);
  }
  if (o.json) {
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t i = 0; i < tasks->size(); ++i) {
      const io::TaskSummary& t = (*tasks)[i];
      list.push_back({{"name", t.name},
                      {"actions", t.actions},
                      {"episodes", t.episodes},
                      {"categories", t.categories},
                      {"step", t.step},
                      {"with_correct_action", records[i].known},
                      {"wrong_actions", records[i].wrong}});
    }
    std::cout << nlohmann::json{{"tasks", list}}.dump(2) << '\n';
    return kExitOk;
  }
  TextTable table({"task", "actions", "episodes", "categories", "wrong actions"});
  for (std::size_t i = 0; i < tasks->size(); ++i) {
    const io::TaskSummary& t = (*tasks)[i];
    std::string actions;
    for (const std::string& a : t.actions) actions += (actions.empty() ? "" : ",") + a;
    const TaskRecord& r = records[i];
    table.addRow({t.name, actions, std::to_string(t.episodes), std::to_string(t.categories),
                  r.known == 0 ? std::string("-")
                               : std::to_string(r.wrong) + " of " + std::to_string(r.known)});
  }
  table.print(std::cout);
  std::cout << "wrong actions: the learner's own choice against the right action, where the "
               "input named it\n";
  return kExitOk;
}

}  // namespace

void addKbCommand(CLI::App& app, Runner& runner) {
  auto o = std::make_shared<KbOptions>();
  auto* kb =
      app.add_subcommand("kb",
                         "Look into a knowledge store: show, export, import, history, graph; "
                         "its tasks (tasks); start a second task from one (new-task)");
  kb->add_option("--kb", o->kb, "the knowledge store (SQLite)")->required();
  kb->add_option("--task", o->task,
                 "the file's task to look into, import into or start from (default: its first; "
                 "kb tasks lists them)");
  kb->require_subcommand(1);
  auto* show_cmd = kb->add_subcommand("show", "categories, experiences, weights, similarities");
  show_cmd->add_flag("--json", o->json, "print JSON (with categories, weights, episodes)");
  show_cmd->callback([o, &runner] { runner = [o] { return show(*o); }; });
  auto* export_cmd = kb->add_subcommand("export", "the knowledge as JSON (docs/file_formats.md)");
  export_cmd->add_flag("--json", o->json, "JSON (the only export format)");
  export_cmd->add_option("-o,--output", o->output, "output file; standard output by default");
  export_cmd->callback([o, &runner] { runner = [o] { return exportKnowledge(*o); }; });
  auto* import_cmd = kb->add_subcommand(
      "import", "load exported knowledge: a new store, or the current state of an existing one");
  import_cmd->add_option("file", o->input, "a JSON export")->required();
  import_cmd->callback([o, &runner] { runner = [o] { return importKnowledge(*o); }; });
  auto* history_cmd = kb->add_subcommand("history", "the episode log");
  history_cmd->add_flag("--json", o->json, "print JSON");
  history_cmd->callback([o, &runner] { runner = [o] { return history(*o); }; });
  auto* graph_cmd = kb->add_subcommand("graph", "draw the knowledge graph with Graphviz");
  graph_cmd->add_option("-o,--output", o->output, "OUT.svg, OUT.png or OUT.dot")->required();
  graph_cmd
      ->add_option("--min-similarity", o->min_similarity,
                   "draw similarity edges at or above this normalised similarity")
      ->capture_default_str();
  graph_cmd->callback([o, &runner] { runner = [o] { return graph(*o); }; });
  auto* tasks_cmd = kb->add_subcommand("tasks", "the tasks the file holds");
  tasks_cmd->add_flag("--json", o->json, "print JSON");
  tasks_cmd->callback([o, &runner] { runner = [o] { return listTasks(*o); }; });
  auto* task_cmd = kb->add_subcommand(
      "new-task",
      "a second task on the same objects: other actions, the categories of --task without "
      "their experiences (docs/algorithm.md, D57, D59); added to this file (--name) or in a new "
      "one (-o); no other task is changed");
  task_cmd->add_option("--name", o->name, "the new task's name, a task added to this file");
  task_cmd->add_option("-o,--output", o->output,
                       "a new file (SQLite; must not exist) for the new task instead");
  task_cmd->add_option("--actions", o->actions, "the new task's actions, e.g. hand-over,leave")
      ->required()
      ->delimiter(',');
  task_cmd
      ->add_option("--categories", o->categories,
                   "which categories it starts from: combinations (each combination of vectors "
                   "a category's objects showed a category of its own) or as-formed")
      ->capture_default_str();
  task_cmd
      ->add_option("--weights", o->weights,
                   "what it takes of this store's feature weights: reset or keep")
      ->capture_default_str();
  task_cmd->add_option("--seed", o->seed, "seed of the new task's learner")->capture_default_str();
  task_cmd->add_flag("--from-nothing", o->from_nothing,
                     "start without categories (the features and options of --task, none of its "
                     "knowledge): to compare with a transfer, or for a task unlike the others");
  task_cmd->callback([o, &runner] { runner = [o] { return newTask(*o); }; });
}

}  // namespace hybridcat::cli
