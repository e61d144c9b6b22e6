#include "hybridcat/eval/sorting/image_objects.h"

#include <algorithm>
#include <string>

#include "../parallel_for.h"

namespace hybridcat::eval::sorting {

render::ObjectKind objectKindOf(SortingType type) {
  switch (type) {
    case SortingType::RedApple:
    case SortingType::GreenApple:
    case SortingType::BrownApple:
      return render::ObjectKind::Apple;
    default:
      return render::ObjectKind::Block;
  }
}

render::ColorClass colorClassOf(SortingType type) {
  switch (type) {
    case SortingType::RedApple:
    case SortingType::RedBlock:
      return render::ColorClass::Red;
    case SortingType::GreenApple:
    case SortingType::GreenBlock:
      return render::ColorClass::Green;
    case SortingType::BrownApple:
      return render::ColorClass::Brown;
    case SortingType::YellowBlock:
      return render::ColorClass::Yellow;
  }
  return render::ColorClass::Other;
}

Result<std::vector<double>> perceivedFeatures(SortingType type,
                                              const vision::Perception& perception,
                                              const render::SceneOptions& scene,
                                              Rng& rng) {
  Error last{ErrorCode::NoObject, ""};
  for (int attempt = 0; attempt < kImageAttempts; ++attempt) {
    const render::SceneSpec spec =
        render::randomScene(objectKindOf(type), colorClassOf(type), scene, rng);
    const render::RenderedScene rendered = render::renderScene(spec);
    std::string name(toString(type));
    name += " picture " + std::to_string(attempt + 1);
    auto percept = perception.perceive(rendered.image, name);
    if (percept) return percept->featureValues();
    last = percept.error();
  }
  return last;
}

Result<ObjectStream> makeImageMultiset(const SortingScenarioOptions& options,
                                       Rng& rng,
                                       std::size_t threads) {
  if (auto error = options.validate()) return *error;
  static const Result<vision::Perception> shipped = vision::Perception::withShippedModels();
  if (!options.perception && !shipped) return shipped.error();
  const vision::Perception* perception = options.perception ? options.perception.get() : &*shipped;
  const Schema expected = Schema::sortingScenario();
  if (perception->schema() != expected) {
    return Error{ErrorCode::InvalidArgument,
                 "the perception's features " + perception->schema().describe() +
                     " are not the sorting scenario's " + expected.describe()};
  }
  ObjectStream stream{perception->schema(), ActionSet::sortingScenario(), {}};
  // Each object gets its own scene stream, drawn in order, so threads cannot change a pixel.
  const std::vector<SortingType> types = multisetTypes(options);
  std::vector<std::uint64_t> seeds;
  for (SortingType type : types) {
    StreamItem item;
    item.type = std::string(toString(type));
    item.correct_action = correctAction(type);
    stream.items.push_back(std::move(item));
    seeds.push_back(rng.engine()());
  }
  std::vector<std::optional<Error>> errors(stream.items.size());
  const render::SceneOptions scene;
  detail::parallelFor(stream.items.size(), threads, [&](std::size_t i) {
    Rng object_rng(seeds[i]);
    auto values = perceivedFeatures(types[i], *perception, scene, object_rng);
    if (values) {
      stream.items[i].values = std::move(*values);
    } else {
      errors[i] = values.error();
    }
  });
  for (const auto& error : errors) {
    if (error) return *error;
  }
  return stream;
}

std::size_t misperceivedCount(const ObjectStream& stream) {
  std::size_t wrong = 0;
  for (const StreamItem& item : stream.items) {
    const auto type = enumNames(SortingType{}).find(item.type);
    if (!type) continue;
    const std::vector<double> truth = exactFeatures(*type);
    for (std::size_t f = 0; f < stream.schema.featureCount(); ++f) {
      const auto from = static_cast<std::ptrdiff_t>(stream.schema.offset(f));
      const auto to = from + static_cast<std::ptrdiff_t>(stream.schema.width(f));
      const auto seen = std::max_element(item.values.begin() + from, item.values.begin() + to) -
                        item.values.begin();
      const auto meant = std::max_element(truth.begin() + from, truth.begin() + to) - truth.begin();
      if (seen != meant) {
        ++wrong;
        break;
      }
    }
  }
  return wrong;
}

}  // namespace hybridcat::eval::sorting
