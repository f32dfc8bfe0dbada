#include "core/osm/synthetic_extract.h"

#include <algorithm>
#include <osmium/builder/attr.hpp>
#include <osmium/io/any_output.hpp>
#include <osmium/memory/buffer.hpp>
#include <string>
#include <vector>

#include "core/env/projection.h"
#include "core/error.h"
#include "core/random/rng.h"

namespace uavmarl::osm {
namespace {

using namespace osmium::builder::attr;  // NOLINT: the attribute DSL is made to be read this way

// Per million nodes, about what a European city extract holds: one facility node in 2,000,
// a facility way in 5,000, a multipolygon in 50,000; street ways of 10 nodes. A small
// extract still gets enough facilities for a scenario (the minimums).
constexpr int64_t kNodesPerFacilityNode = 2'000;
constexpr int64_t kNodesPerFacilityWay = 5'000;
constexpr int64_t kNodesPerMultipolygon = 50'000;
constexpr int64_t kMinFacilityNodes = 50;
constexpr int64_t kMinFacilityWays = 20;
constexpr int64_t kMinMultipolygons = 2;
// Streets spread over 3 times the grid's width and height, facilities over 1.5 times: most
// of the file lies outside the grid's box, and about 44% of the facilities inside it.
constexpr double kStreetSpread = 3.0;
constexpr double kFacilitySpread = 1.5;
constexpr int kStreetNodes = 10;
constexpr size_t kFlushBytes = 4 << 20;

class ExtractWriter {
 public:
  ExtractWriter(const std::string& path, const SyntheticExtractSpec& spec, const EnvConfig& config)
      : plane_(config.center_lat, config.center_lon),
        half_width_m_(0.5 * config.grid_width * config.cell_m),
        half_height_m_(0.5 * config.grid_height * config.cell_m),
        rng_(spec.seed),
        writer_(osmium::io::File{path}, header(), osmium::io::overwrite::allow) {}

  SyntheticExtractCounts write(int64_t total_nodes) {
    const int64_t multipolygons = std::max(kMinMultipolygons, total_nodes / kNodesPerMultipolygon);
    const int64_t facility_ways = std::max(kMinFacilityWays, total_nodes / kNodesPerFacilityWay);
    const int64_t facility_nodes = std::max(kMinFacilityNodes, total_nodes / kNodesPerFacilityNode);
    // Each multipolygon: an outer square drawn as two ways (6 nodes) and an inner square
    // (4 nodes); each facility way: a square of 4 nodes.
    const int64_t geometry_nodes = multipolygons * 10 + facility_ways * 4;
    const int64_t plain_nodes = std::max<int64_t>(0, total_nodes - geometry_nodes - facility_nodes);
    write_plain_nodes(plain_nodes);
    write_facility_nodes(facility_nodes);
    for (int64_t i = 0; i < facility_ways; ++i) shapes_.push_back(square(4));
    for (int64_t i = 0; i < multipolygons; ++i) {
      shapes_.push_back(square(6));
      shapes_.push_back(square(4, 0.3));
    }
    flush_if_full(true);
    write_streets(plain_nodes);
    write_facility_ways(facility_ways);
    write_multipolygons(multipolygons, facility_ways);
    flush_if_full(true);
    writer_.close();
    counts_.nodes = next_node_ - 1;
    return counts_;
  }

 private:
  static osmium::io::Header header() {
    osmium::io::Header h;
    h.set("generator", "uavmarl bench osm");
    return h;
  }

  osmium::Location random_location(double spread) {
    const PlanePoint p{(2.0 * rng_.uniform() - 1.0) * spread * half_width_m_,
                       (2.0 * rng_.uniform() - 1.0) * spread * half_height_m_};
    return osmium::Location{plane_.lon_of(p), plane_.lat_of(p)};
  }

  void flush_if_full(bool force = false) {
    if (buffer_.committed() == 0 || (!force && buffer_.committed() < kFlushBytes)) return;
    writer_(std::move(buffer_));
    buffer_ = osmium::memory::Buffer{kFlushBytes * 2, osmium::memory::Buffer::auto_grow::yes};
  }

  void write_plain_nodes(int64_t count) {
    for (int64_t i = 0; i < count; ++i) {
      osmium::builder::add_node(buffer_, _id(next_node_++), _version(1),
                                _location(random_location(kStreetSpread)));
      flush_if_full();
    }
  }

  // A quarter each: amenity=hospital, amenity=clinic, healthcare=clinic, and something the
  // importer must ignore; every third one unnamed.
  void write_facility_nodes(int64_t count) {
    static const char* const kTags[][2] = {{"amenity", "hospital"},
                                           {"amenity", "clinic"},
                                           {"healthcare", "clinic"},
                                           {"amenity", "school"},
                                           {"healthcare", "pharmacy"}};
    for (int64_t i = 0; i < count; ++i) {
      const auto* tag = kTags[i % 5];
      const int64_t id = next_node_++;
      const std::string name = "Synthetic " + std::string(tag[1]) + " " + std::to_string(id);
      if (tag[1] == std::string("hospital") || tag[1] == std::string("clinic"))
        ++counts_.facilities;
      if (i % 3 == 0) {
        osmium::builder::add_node(buffer_, _id(id), _version(1),
                                  _location(random_location(kFacilitySpread)),
                                  _tag(tag[0], tag[1]));
      } else {
        osmium::builder::add_node(buffer_, _id(id), _version(1),
                                  _location(random_location(kFacilitySpread)), _tag(tag[0], tag[1]),
                                  _tag("name", name));
      }
      flush_if_full();
    }
  }

  // `corners` nodes around a random centre, 20 to 200 m across, scaled by `scale`; returns
  // the ids, the first repeated at the end.
  std::vector<int64_t> square(int corners, double scale = 1.0) {
    const osmium::Location centre = random_location(kFacilitySpread);
    const PlanePoint c = plane_.to_plane(centre.lat(), centre.lon());
    const double half_m = scale * (10.0 + 90.0 * rng_.uniform());
    std::vector<int64_t> ids;
    for (int k = 0; k < corners; ++k) {
      // Corners on a square's outline, counter-clockwise, `corners` of them.
      const double t = static_cast<double>(k) / corners * 4.0;
      const int side = static_cast<int>(t);
      const double f = t - side;
      const double xs[] = {-1 + 2 * f, 1, 1 - 2 * f, -1};
      const double ys[] = {-1, -1 + 2 * f, 1, 1 - 2 * f};
      const PlanePoint p{c.east_m + half_m * xs[side], c.north_m + half_m * ys[side]};
      const int64_t id = next_node_++;
      osmium::builder::add_node(buffer_, _id(id), _version(1),
                                _location(plane_.lon_of(p), plane_.lat_of(p)));
      ids.push_back(id);
    }
    ids.push_back(ids.front());
    return ids;
  }

  void write_streets(int64_t plain_nodes) {
    std::vector<int64_t> refs(kStreetNodes);
    for (int64_t first = 1; first + kStreetNodes <= plain_nodes; first += 2 * kStreetNodes) {
      for (int k = 0; k < kStreetNodes; ++k) refs[k] = first + k;
      osmium::builder::add_way(buffer_, _id(next_way_++), _version(1), _nodes(refs),
                               _tag("highway", "residential"));
      ++counts_.ways;
      flush_if_full();
    }
  }

  void write_facility_ways(int64_t count) {
    for (int64_t i = 0; i < count; ++i) {
      const char* key = i % 2 == 0 ? "amenity" : "healthcare";
      const std::string name = "Synthetic hospital w" + std::to_string(next_way_);
      osmium::builder::add_way(buffer_, _id(next_way_++), _version(1), _nodes(shapes_[i]),
                               _tag(key, "hospital"), _tag("building", "hospital"),
                               _tag("name", name));
      ++counts_.ways;
      ++counts_.facilities;
      flush_if_full();
    }
  }

  // The outer square split in two ways that meet end to end, and the inner square.
  void write_multipolygons(int64_t count, int64_t first_shape) {
    for (int64_t i = 0; i < count; ++i) {
      const std::vector<int64_t>& outer = shapes_[first_shape + 2 * i];
      const std::vector<int64_t>& inner = shapes_[first_shape + 2 * i + 1];
      const int64_t west = next_way_++;
      const int64_t east = next_way_++;
      const int64_t hole = next_way_++;
      osmium::builder::add_way(buffer_, _id(west), _version(1),
                               _nodes(std::vector<int64_t>(outer.begin(), outer.begin() + 4)));
      osmium::builder::add_way(buffer_, _id(east), _version(1),
                               _nodes(std::vector<int64_t>(outer.begin() + 3, outer.end())));
      osmium::builder::add_way(buffer_, _id(hole), _version(1), _nodes(inner));
      counts_.ways += 3;
      relations_.push_back({west, east, hole});
    }
    flush_if_full(true);
    for (size_t r = 0; r < relations_.size(); ++r) {
      const auto& ways = relations_[r];
      const std::string name = "Synthetic hospital campus r" + std::to_string(r + 1);
      osmium::builder::add_relation(buffer_, _id(static_cast<int64_t>(r + 1)), _version(1),
                                    _member(osmium::item_type::way, ways[0], "outer"),
                                    _member(osmium::item_type::way, ways[1], "outer"),
                                    _member(osmium::item_type::way, ways[2], "inner"),
                                    _tag("type", "multipolygon"), _tag("amenity", "hospital"),
                                    _tag("name", name));
      ++counts_.relations;
      ++counts_.facilities;
    }
  }

  LocalPlane plane_;
  double half_width_m_;  // of the grid
  double half_height_m_;
  Rng rng_;
  osmium::io::Writer writer_;
  osmium::memory::Buffer buffer_{kFlushBytes * 2, osmium::memory::Buffer::auto_grow::yes};
  std::vector<std::vector<int64_t>> shapes_;
  std::vector<std::array<int64_t, 3>> relations_;
  int64_t next_node_ = 1;
  int64_t next_way_ = 1;
  SyntheticExtractCounts counts_;
};

}  // namespace

SyntheticExtractCounts write_synthetic_extract(const std::string& path,
                                               const SyntheticExtractSpec& spec,
                                               const EnvConfig& config) {
  try {
    return ExtractWriter(path, spec, config).write(spec.nodes);
  } catch (const std::exception& e) {
    throw RunError("cannot write the synthetic extract '" + path + "': " + e.what());
  }
}

}  // namespace uavmarl::osm
