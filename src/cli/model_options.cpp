// --segment, --feature-angle and --circle-sectors, shared by `model`, `classify` and `generate`
// (cli/model_options.hpp).
#include "cli/model_options.hpp"

#include <map>
#include <string>
#include <vector>

namespace funsheet::cli {

void add_model_options(CLI::App& app, ModelOptions& o, bool* auto_sectors) {
  using S = ModelOptions::Segmentation;
  const std::map<std::string, S> names{{"auto", S::automatic}, {"polygons", S::polygons}, {"feature-angle", S::feature_angle}};
  std::string current;  // the name of o's segmentation, shown as the default
  std::vector<std::string> keys;
  for (const auto& [name, s] : names) {
    keys.push_back(name);
    if (s == o.segmentation) current = name;
  }
  app.add_option_function<std::string>(
         "--segment", [&o, names](const std::string& name) { o.segmentation = names.at(name); },
         "how facets are grouped into surfaces: auto (triangle-only STL/OBJ/PLY and tet meshes by the feature angle, "
         "other models by coplanarity), polygons (coplanar neighbours), feature-angle")
      ->check(CLI::IsMember(keys))
      ->default_str(current);
  app.add_option("--feature-angle", o.feature_angle_deg,
                 "degrees; facets whose normals differ more are on different surfaces (triangle meshes)")
      ->check(CLI::Range(0.0, 180.0))
      ->capture_default_str();
  const std::string what =
      "block faces along each full circle: 4 (two planes through its axis) or 8 (four planes, 45 degrees apart: "
      "shallower arcs per block, more blocks)";
  if (!auto_sectors) {  // read as text, so that a wrong value is named as the others are ("auto not in {4,8}")
    app.add_option_function<std::string>(
           "--circle-sectors", [&o](const std::string& v) { o.circle_sectors = std::stoi(v); }, what + "; docs/models.md")
        ->check(CLI::IsMember({"4", "8"}))
        ->default_str(std::to_string(o.circle_sectors));
    return;
  }
  *auto_sectors = true;
  app.add_option_function<std::string>(
         "--circle-sectors",
         [&o, auto_sectors](const std::string& v) {
           *auto_sectors = v == "auto";
           if (!*auto_sectors) o.circle_sectors = std::stoi(v);
         },
         what + "; auto: 4, and the run again with 8 at the circles beside refined hexes that fold with 4 "
                "(docs/models.md)")
      ->check(CLI::IsMember({"4", "8", "auto"}))
      ->default_str("auto");
}

}  // namespace funsheet::cli
