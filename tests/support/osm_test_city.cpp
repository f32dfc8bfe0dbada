#include "tests/support/osm_test_city.h"

#include <cstdio>
#include <vector>

#include "core/env/projection.h"

namespace uavmarl::test {
namespace {

class CityWriter {
 public:
  explicit CityWriter(const EnvConfig& config)
      : config_(config), plane_(config.center_lat, config.center_lon) {}

  // A point `de_m`, `dn_m` metres from the centre of `cell`.
  PlanePoint in_cell(Cell cell, double de_m = 0.0, double dn_m = 0.0) const {
    return {(cell.x + 0.5) * config_.cell_m - config_.grid_width * config_.cell_m / 2.0 + de_m,
            (cell.y + 0.5) * config_.cell_m - config_.grid_height * config_.cell_m / 2.0 + dn_m};
  }

  void node(int id, PlanePoint p, const std::string& tags = "") {
    char line[256];
    std::snprintf(line, sizeof line, "  <node id=\"%d\" version=\"1\" lat=\"%.7f\" lon=\"%.7f\"",
                  id, plane_.lat_of(p), plane_.lon_of(p));
    nodes_ += line;
    nodes_ += tags.empty() ? "/>\n" : ">\n" + tags + "  </node>\n";
  }

  // A square of side `side_m` around p, nodes first_id.. (counter-clockwise); returns the ids
  // in order, the first repeated at the end.
  std::vector<int> square(int first_id, PlanePoint p, double side_m) {
    const double h = side_m / 2.0;
    const PlanePoint corners[] = {{p.east_m - h, p.north_m - h},
                                  {p.east_m + h, p.north_m - h},
                                  {p.east_m + h, p.north_m + h},
                                  {p.east_m - h, p.north_m + h}};
    std::vector<int> ids;
    for (int k = 0; k < 4; ++k) {
      node(first_id + k, corners[k]);
      ids.push_back(first_id + k);
    }
    ids.push_back(first_id);
    return ids;
  }

  void way(int id, const std::vector<int>& nodes, const std::string& tags = "") {
    ways_ += "  <way id=\"" + std::to_string(id) + "\" version=\"1\">\n";
    for (const int n : nodes) ways_ += "    <nd ref=\"" + std::to_string(n) + "\"/>\n";
    ways_ += tags + "  </way>\n";
  }

  void relation(const std::string& text) { relations_ += text; }
  // Sorted as osmium writes extracts: nodes, then ways, then relations.
  std::string text() const {
    return "<?xml version='1.0' encoding='UTF-8'?>\n"
           "<osm version=\"0.6\" generator=\"uavmarl tests\">\n" +
           nodes_ + ways_ + relations_ + "</osm>\n";
  }

 private:
  const EnvConfig& config_;
  LocalPlane plane_;
  std::string nodes_;
  std::string ways_;
  std::string relations_;
};

std::string tag(const std::string& k, const std::string& v) {
  return "    <tag k=\"" + k + "\" v=\"" + v + "\"/>\n";
}

}  // namespace

std::string osm_test_city_xml(const EnvConfig& config) {
  CityWriter city(config);
  city.node(1, city.in_cell(kNodeHospitalCell),
            tag("amenity", "hospital") + tag("name", "Node Hospital"));
  city.node(2, city.in_cell(kUnnamedNodeCell), tag("healthcare", "clinic"));
  city.node(3, city.in_cell(kTwinCell, -100, 0),
            tag("amenity", "clinic") + tag("name", "Twin Clinic"));
  city.node(8, city.in_cell(kTwinCell, 100, 50),
            tag("amenity", "clinic") + tag("name", "Twin Clinic B"));
  city.node(9, city.in_cell(kSameNameCells[0]),
            tag("amenity", "clinic") + tag("name", "Same Name"));
  city.node(10, city.in_cell(kSameNameCells[1]),
            tag("amenity", "clinic") + tag("name", "Same Name"));
  city.node(5, city.in_cell({15, 15}), tag("amenity", "school") + tag("name", "School"));
  city.node(7, city.in_cell({16, 16}), tag("healthcare", "pharmacy") + tag("name", "Pharmacy"));
  city.node(6, city.in_cell({40, 3}), tag("amenity", "hospital") + tag("name", "Far Hospital"));
  // A street through the city, and two plain nodes.
  city.node(20, city.in_cell({1, 1}));
  city.node(21, city.in_cell({2, 1}));
  city.way(30, {20, 21}, tag("highway", "residential"));

  const std::vector<int> way_hospital = city.square(100, city.in_cell(kWayHospitalCell), 200);
  city.way(10, way_hospital, tag("healthcare", "hospital") + tag("name", "Way Hospital"));
  // A long clinic, 700 m x 100 m, drawn with eight extra vertices on its west end: its
  // centroid is the cell centre, the mean of its vertices 233 m west, in the next cell.
  {
    const PlanePoint c = city.in_cell(kLongClinicCell);
    std::vector<int> ids;
    const PlanePoint outline[] = {{c.east_m - 350, c.north_m - 50},
                                  {c.east_m + 350, c.north_m - 50},
                                  {c.east_m + 350, c.north_m + 50},
                                  {c.east_m - 350, c.north_m + 50}};
    for (int k = 0; k < 4; ++k) {
      city.node(130 + k, outline[k]);
      ids.push_back(130 + k);
    }
    for (int k = 0; k < 8; ++k) {  // down the west side, from north to south
      city.node(140 + k, {c.east_m - 350, c.north_m + 40 - 10.0 * k});
      ids.push_back(140 + k);
    }
    ids.push_back(130);
    city.way(13, ids, tag("amenity", "clinic") + tag("name", "Long Clinic"));
  }
  // A hospital outline 20 km east of the grid: beyond the margin whose nodes are kept.
  const std::vector<int> far_way = city.square(120, city.in_cell({80, 3}), 100);
  city.way(12, far_way, tag("amenity", "hospital") + tag("name", "Far Way Hospital"));
  const std::vector<int> unnamed_way = city.square(110, city.in_cell(kUnnamedWayCell), 100);
  city.way(11, unnamed_way, tag("amenity", "clinic") + tag("building", "yes"));

  // The campus: the outer square (nodes 200-203) as two ways that meet end to end, drawn in
  // opposite directions, and a hole (nodes 210-213).
  const std::vector<int> outer = city.square(200, city.in_cell(kCampusCell), 600);
  const std::vector<int> hole = city.square(210, city.in_cell(kCampusCell, 100, 100), 200);
  city.way(40, {outer[0], outer[1], outer[2]});
  city.way(41, {outer[0], outer[3], outer[2]});
  city.way(42, hole);
  // A multipolygon with a node for its only member: nothing to draw, left out with a warning.
  city.relation(
      "  <relation id=\"2\" version=\"1\">\n"
      "    <member type=\"node\" ref=\"1\" role=\"\"/>\n" +
      tag("type", "multipolygon") + tag("amenity", "clinic") + tag("name", "Broken Relation") +
      "  </relation>\n");
  city.relation(
      "  <relation id=\"1\" version=\"1\">\n"
      "    <member type=\"way\" ref=\"40\" role=\"outer\"/>\n"
      "    <member type=\"way\" ref=\"41\" role=\"outer\"/>\n"
      "    <member type=\"way\" ref=\"42\" role=\"inner\"/>\n" +
      tag("type", "multipolygon") + tag("amenity", "hospital") + tag("name", "Campus Hospital") +
      "  </relation>\n");
  return city.text();
}

}  // namespace uavmarl::test
