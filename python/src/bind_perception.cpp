// hybridcat.Perception: segmentation and the paper's color and shape networks, on numpy images
// (H x W x 3, uint8, BGR as OpenCV's Python gives them) or image files.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <utility>
#include <vector>

#include "bindings.h"
#include "hybridcat/core/enum_names.h"
#include "hybridcat/vision/image_input.h"
#include "hybridcat/vision/percept_json.h"
#include "hybridcat/vision/perception.h"

namespace hybridcat::python {
namespace {

using vision::Perception;

struct PerceptView {
  vision::Percept percept;
  Schema schema;
  cv::Size original;  // the size of the image perceived, which mask and box refer to
};

vision::PerceptionOptions perceptionOptions(const std::string& mode,
                                            double unknown_above,
                                            bool unknown_as_value) {
  vision::PerceptionOptions options;
  options.segmentation.mode = valueOr(fromString<vision::SegmentationMode>(mode));
  options.unknown_above = unknown_above;
  options.unknown_as_value = unknown_as_value;
  if (auto error = options.validate()) raise(*error);
  return options;
}

// A copy of a numpy image as an 8-bit BGR cv::Mat (a grey image is made BGR).
cv::Mat imageFromArray(const py::array& given) {
  if (given.dtype().kind() != 'u' || given.itemsize() != 1) {
    raise({ErrorCode::InvalidInput,
           "image: expected dtype uint8, got " + std::string(py::str(given.dtype()))});
  }
  const auto array = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>(given);
  const bool grey = array.ndim() == 2;
  if (!grey && !(array.ndim() == 3 && array.shape(2) == 3)) {
    std::string shape;
    for (py::ssize_t d = 0; d < array.ndim(); ++d) {
      shape += (d ? " x " : "") + std::to_string(array.shape(d));
    }
    raise(
        {ErrorCode::InvalidInput, "image: expected H x W x 3 (BGR) or H x W (grey), got " + shape});
  }
  const int rows = static_cast<int>(array.shape(0));
  const int cols = static_cast<int>(array.shape(1));
  // cv::Mat wants a mutable pointer; this view is only read (cloned or converted below).
  const cv::Mat view(rows, cols, grey ? CV_8UC1 : CV_8UC3, const_cast<std::uint8_t*>(array.data()));
  cv::Mat image;
  if (grey) {
    cv::cvtColor(view, image, cv::COLOR_GRAY2BGR);
  } else {
    image = view.clone();
  }
  return image;
}

// The image an argument names: a numpy array or the path of an image file, and its name for
// error messages.
std::pair<cv::Mat, std::string> imageOf(const py::handle& image) {
  cv::Mat mat;
  std::string name = "image";
  if (py::isinstance<py::str>(image) || py::hasattr(image, "__fspath__")) {
    name = py::str(py::module_::import("os").attr("fspath")(image));
    py::gil_scoped_release release;
    mat = valueOr(vision::loadColorImage(name));
  } else if (py::isinstance<py::array>(image)) {
    mat = imageFromArray(image.cast<py::array>());
  } else {
    raise(
        {ErrorCode::InvalidInput, "image: expected a numpy array or a path, got " +
                                      std::string(py::str(py::type::of(image).attr("__name__")))});
  }
  return {mat, name};
}

PerceptView perceive(const Perception& perception, const py::handle& image) {
  const auto [mat, name] = imageOf(image);
  std::optional<Result<vision::Percept>> percept;
  {
    py::gil_scoped_release release;
    percept = perception.perceive(mat, name);
  }
  return {valueOr(std::move(*percept)), perception.schema(), mat.size()};
}

std::vector<PerceptView> perceiveAll(const Perception& perception, const py::handle& image) {
  const auto [mat, name] = imageOf(image);
  std::optional<Result<std::vector<vision::Percept>>> percepts;
  {
    py::gil_scoped_release release;
    percepts = perception.perceiveAll(mat, name);
  }
  std::vector<PerceptView> views;
  for (vision::Percept& percept : valueOr(std::move(*percepts))) {
    views.push_back({std::move(percept), perception.schema(), mat.size()});
  }
  return views;
}

py::dict percentages(const PerceptView& v) {
  py::dict dict;
  for (std::size_t f = 0; f < v.schema.featureCount(); ++f) {
    const Feature& feature = v.schema.feature(f);
    py::dict classes;
    for (std::size_t c = 0; c < v.percept.percentages[f].size(); ++c) {
      classes[py::str(feature.characteristics[c])] = v.percept.percentages[f][c];
    }
    dict[py::str(feature.name)] = classes;
  }
  return dict;
}

py::dict inputs(const PerceptView& v) {
  py::dict dict;
  for (std::size_t f = 0; f < v.schema.featureCount(); ++f) {
    dict[py::str(v.schema.feature(f).name)] = v.percept.inputs[f];
  }
  return dict;
}

py::dict novelty(const PerceptView& v) {
  py::dict dict;
  for (std::size_t f = 0; f < v.schema.featureCount() && f < v.percept.novelty.size(); ++f) {
    if (v.percept.novelty[f]) dict[py::str(v.schema.feature(f).name)] = *v.percept.novelty[f];
  }
  return dict;
}

py::list unknown(const PerceptView& v) {
  py::list list;
  for (std::size_t f = 0; f < v.schema.featureCount() && f < v.percept.unknown.size(); ++f) {
    if (v.percept.unknown[f]) list.append(py::str(v.schema.feature(f).name));
  }
  return list;
}

py::array_t<double> values(const PerceptView& v) {
  const auto flat = v.percept.featureValues();
  py::array_t<double> array(static_cast<py::ssize_t>(flat.size()));
  std::copy(flat.begin(), flat.end(), array.mutable_data());
  return array;
}

// The object's mask at the size of the image given (segmentation works on a reduced copy).
py::array_t<std::uint8_t> mask(const PerceptView& v) {
  cv::Mat full;
  cv::resize(v.percept.segmentation.mask, full, v.original, 0, 0, cv::INTER_NEAREST);
  py::array_t<std::uint8_t> array({full.rows, full.cols});
  for (int r = 0; r < full.rows; ++r) {
    std::copy(full.ptr<std::uint8_t>(r), full.ptr<std::uint8_t>(r) + full.cols,
              array.mutable_data(r, 0));
  }
  return array;
}

py::tuple box(const PerceptView& v) {
  const auto& s = v.percept.segmentation;
  const double k = 1.0 / s.scale;
  return py::make_tuple(std::lround(s.box.x * k), std::lround(s.box.y * k),
                        std::lround(s.box.width * k), std::lround(s.box.height * k));
}

}  // namespace

void bindPerception(py::module_& module) {
  py::class_<PerceptView>(module, "Percept", "What perception saw in one image.")
      .def_property_readonly("percentages", &percentages,
                             "Per feature, each class's share: {'color': {'red': 0.97, ...}, ...}.")
      .def_property_readonly("values", &values,
                             "Every percentage in the learner's order: pass it to "
                             "Learner.perceive().")
      .def_property_readonly("inputs", &inputs,
                             "Per feature, the network's inputs (the feature vector).")
      .def_property_readonly("novelty", &novelty,
                             "Per feature whose model can tell, how unlike its training data the "
                             "object is: above 1 farther than nearly all of the class's own "
                             "examples, {'color': 0.4}.")
      .def_property_readonly("unknown", &unknown,
                             "The features whose value the models do not know: ['color'] for a "
                             "color far from red, green, yellow and brown.")
      .def_property_readonly("mask", &mask, "The object's mask (H x W, uint8, 255 on the object).")
      .def_property_readonly("box", &box, "The object's upright bounding box (x, y, w, h).")
      .def_property_readonly(
          "competing", [](const PerceptView& v) { return v.percept.segmentation.competing; },
          "Object-like regions that competed with the chosen one.")
      .def_property_readonly(
          "solidity", [](const PerceptView& v) { return v.percept.segmentation.solidity; },
          "The mask's area over its convex hull's: below 0.9 possibly several touching objects "
          "or one partly hidden.")
      .def(
          "to_dict",
          [](const PerceptView& v) { return toPython(vision::perceptToJson(v.percept, v.schema)); },
          "As `hybridcat classify --json` writes one picture (an entry of its images).");

  py::class_<Perception, std::shared_ptr<Perception>>(module, "Perception", R"(
The subsymbolic half (paper: Feature extraction): the object is segmented, and per feature an
extractor and a multilayer perceptron give class percentages.

    perception = hybridcat.Perception.load_default()
    percept = perception.perceive(cv2.imread("apple.png"))   # or a path
    learner.perceive(percept.values)

Safe to use from several threads; the interpreter lock is released while it works.)")
      .def_static(
          "load_default",
          [](const std::string& mode, double unknown_above, bool unknown_as_value) {
            return std::make_shared<Perception>(valueOr(Perception::withShippedModels(
                perceptionOptions(mode, unknown_above, unknown_as_value))));
          },
          py::arg("mode") = "accurate", py::kw_only(),
          py::arg("unknown_above") = vision::PerceptionOptions{}.unknown_above,
          py::arg("unknown_as_value") = false,
          "The paper's channels with the models shipped in the library; mode 'accurate' "
          "(background model and GrabCut) or 'fast'. A color whose novelty is above "
          "`unknown_above` is called unknown (float('inf'): never); with `unknown_as_value` "
          "the color feature gains the characteristic 'unknown', 1 for such a color.")
      .def_static(
          "load",
          [](const py::handle& directory, const std::string& mode, double unknown_above,
             bool unknown_as_value) {
            const std::string path = py::str(py::module_::import("os").attr("fspath")(directory));
            return std::make_shared<Perception>(valueOr(Perception::fromModelDirectory(
                path, perceptionOptions(mode, unknown_above, unknown_as_value))));
          },
          py::arg("directory"), py::arg("mode") = "accurate", py::kw_only(),
          py::arg("unknown_above") = vision::PerceptionOptions{}.unknown_above,
          py::arg("unknown_as_value") = false,
          "The models a `hybridcat train` wrote to `directory` (color_mlp.yml, shape_mlp.yml).")
      .def("perceive", &perceive, py::arg("image"),
           "Perceives the one object of an image: a numpy array (H x W x 3 uint8 BGR, or H x W "
           "grey) or the path of an image file. Raises NoObjectError when nothing object-like "
           "is found.")
      .def("perceive_all", &perceiveAll, py::arg("image"),
           "Perceives every object of an image, left to right: touching objects are split "
           "where their outline narrows or their colors differ (docs/perception.md, P14). "
           "Raises NoObjectError when nothing object-like is found.")
      .def_property_readonly(
          "schema", [](const Perception& p) { return schemaToPython(p.schema()); },
          "The features and characteristics it produces.");
}

}  // namespace hybridcat::python
