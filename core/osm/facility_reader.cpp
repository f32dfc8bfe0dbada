#include "core/osm/facility_reader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <osmium/io/any_input.hpp>
#include <osmium/osm.hpp>
#include <osmium/thread/pool.hpp>
#include <thread>
#include <utility>

#include "core/error.h"
#include "core/osm/facility_tags.h"
#include "core/osm/footprint.h"
#include "core/osm/ring_assembly.h"

namespace uavmarl::osm {
namespace {

namespace fs = std::filesystem;

// A facility way or relation, placed once the read is over and its ways are known.
struct PendingFacility {
  OsmFacility facility;
  std::vector<int64_t> outer_ways;  // relations: member ways, "inner" role apart
  std::vector<int64_t> inner_ways;
};

// Node ids of the ways kept, flat: way i owns refs[offset, offset + count). Ways arrive in
// id order in a sorted file; sort_once() sorts them when they did not, before any find().
struct WayStore {
  struct Entry {
    int64_t id;
    size_t offset;
    size_t count;
  };
  std::vector<Entry> entries;
  std::vector<int64_t> refs;
  bool sorted = true;

  void add(const osmium::Way& w) {
    const size_t offset = refs.size();
    for (const osmium::NodeRef& ref : w.nodes()) refs.push_back(ref.ref());
    if (!entries.empty() && entries.back().id >= w.id()) sorted = false;
    entries.push_back({w.id(), offset, refs.size() - offset});
  }
  void sort_once() {
    if (sorted) return;
    std::sort(entries.begin(), entries.end(),
              [](const Entry& a, const Entry& b) { return a.id < b.id; });
    sorted = true;
  }
  const Entry* find(int64_t id) const {
    const auto it = std::lower_bound(entries.begin(), entries.end(), id,
                                     [](const Entry& e, int64_t v) { return e.id < v; });
    return it != entries.end() && it->id == id ? &*it : nullptr;
  }
  NodeIds nodes_of(const Entry& e) const {
    return NodeIds(refs.begin() + static_cast<std::ptrdiff_t>(e.offset),
                   refs.begin() + static_cast<std::ptrdiff_t>(e.offset + e.count));
  }
  bool closed(const Entry& e) const {
    return e.count >= 4 && refs[e.offset] == refs[e.offset + e.count - 1];
  }
};

// Locations of the nodes near the grid, by id: appended as the nodes stream (in id order in
// a sorted file), looked up by binary search once the ways begin.
struct NodeLocations {
  std::vector<int64_t> ids;
  std::vector<osmium::Location> locations;
  bool sorted = true;

  void add(int64_t id, osmium::Location location) {
    if (!ids.empty() && ids.back() >= id) sorted = false;
    ids.push_back(id);
    locations.push_back(location);
  }
  void sort_once() {
    if (sorted) return;
    std::vector<size_t> order(ids.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return ids[a] < ids[b]; });
    std::vector<int64_t> sorted_ids(ids.size());
    std::vector<osmium::Location> sorted_locations(ids.size());
    for (size_t i = 0; i < order.size(); ++i) {
      sorted_ids[i] = ids[order[i]];
      sorted_locations[i] = locations[order[i]];
    }
    ids = std::move(sorted_ids);
    locations = std::move(sorted_locations);
    sorted = true;
  }
  // Cheap range test first: most ways of a large extract are far from the grid.
  const osmium::Location* find(int64_t id) const {
    if (ids.empty() || id < ids.front() || id > ids.back()) return nullptr;
    const auto it = std::lower_bound(ids.begin(), ids.end(), id);
    return *it == id ? &locations[static_cast<size_t>(it - ids.begin())] : nullptr;
  }
};

// The grid's box widened by kOutlineMargin_m on every side, on the grid's plane.
class NearGrid {
 public:
  explicit NearGrid(const EnvConfig& config)
      : plane_(config.center_lat, config.center_lon),
        half_width_m_(config.grid_width * config.cell_m / 2.0 + kOutlineMargin_m),
        half_height_m_(config.grid_height * config.cell_m / 2.0 + kOutlineMargin_m) {}
  bool contains(osmium::Location location) const {
    const PlanePoint p =
        plane_.to_plane(location.lat_without_check(), location.lon_without_check());
    return std::fabs(p.east_m) <= half_width_m_ && std::fabs(p.north_m) <= half_height_m_;
  }
  const LocalPlane& plane() const { return plane_; }

 private:
  LocalPlane plane_;
  double half_width_m_;
  double half_height_m_;
};

std::optional<FacilityKind> kind_of(const osmium::TagList& tags) {
  if (tags.empty()) return std::nullopt;
  return facility_kind(tags.get_value_by_key("amenity"), tags.get_value_by_key("healthcare"));
}

OsmFacility facility_from(ObjectType type, int64_t id, FacilityKind kind,
                          const osmium::TagList& tags) {
  OsmFacility f;
  f.type = type;
  f.id = id;
  f.kind = kind;
  if (const char* name = tags.get_value_by_key("name")) f.name = name;
  return f;
}

class FacilityReader {
 public:
  FacilityReader(const std::string& path, const EnvConfig& config, int threads)
      : path_(path), near_(config), pool_(threads) {}

  OsmReadResult read(const osmium::io::File& file) {
    osmium::io::Reader reader{file, osmium::osm_entity_bits::nwr, osmium::io::read_meta::no, pool_};
    while (osmium::memory::Buffer buffer = reader.read()) {
      for (const osmium::memory::Item& item : buffer) dispatch(item);
    }
    reader.close();
    place_ways_and_relations();
    return std::move(result_);
  }

 private:
  void dispatch(const osmium::memory::Item& item) {
    switch (item.type()) {
      case osmium::item_type::node:
        on_node(static_cast<const osmium::Node&>(item));
        break;
      case osmium::item_type::way:
        on_way(static_cast<const osmium::Way&>(item));
        break;
      case osmium::item_type::relation:
        on_relation(static_cast<const osmium::Relation&>(item));
        break;
      default:
        break;
    }
  }

  void check_sorted(osmium::item_type type) {
    if (static_cast<int>(type) < static_cast<int>(last_type_)) {
      throw UsageError("--osm: '" + path_ +
                       "' is not sorted (nodes, then ways, then relations); sort it with "
                       "`osmium sort " +
                       path_ + " -o SORTED.osm.pbf`");
    }
    if (type != last_type_ && type == osmium::item_type::way) locations_.sort_once();
    if (type != last_type_ && type == osmium::item_type::relation) ways_.sort_once();
    last_type_ = type;
  }

  void on_node(const osmium::Node& n) {
    check_sorted(osmium::item_type::node);
    ++result_.nodes_read;
    const osmium::Location location = n.location();
    if (location.valid() && near_.contains(location)) locations_.add(n.id(), location);
    const auto kind = kind_of(n.tags());
    if (!kind) return;
    if (!location.valid()) {
      result_.warnings.push_back(osm_reference(ObjectType::kNode, n.id()) +
                                 ": a facility node without a valid location; left out");
      return;
    }
    OsmFacility f = facility_from(ObjectType::kNode, n.id(), *kind, n.tags());
    f.lat = location.lat();
    f.lon = location.lon();
    result_.facilities.push_back(std::move(f));
  }

  void on_way(const osmium::Way& w) {
    check_sorted(osmium::item_type::way);
    ++result_.ways_read;
    const bool near =
        std::any_of(w.nodes().begin(), w.nodes().end(),
                    [&](const osmium::NodeRef& r) { return locations_.find(r.ref()) != nullptr; });
    const auto kind = kind_of(w.tags());
    if (!near) {
      if (kind) ++result_.facilities_far;
      return;
    }
    ways_.add(w);
    if (kind)
      pending_.push_back({facility_from(ObjectType::kWay, w.id(), *kind, w.tags()), {w.id()}, {}});
  }

  void on_relation(const osmium::Relation& r) {
    check_sorted(osmium::item_type::relation);
    ++result_.relations_read;
    const auto kind = kind_of(r.tags());
    if (!kind || !r.tags().has_tag("type", "multipolygon")) return;
    PendingFacility pending{facility_from(ObjectType::kRelation, r.id(), *kind, r.tags()), {}, {}};
    for (const osmium::RelationMember& m : r.members()) {
      if (m.type() != osmium::item_type::way) continue;
      auto& list = std::string_view(m.role()) == "inner" ? pending.inner_ways : pending.outer_ways;
      list.push_back(m.ref());
    }
    pending_.push_back(std::move(pending));
  }

  // The rings of a list of ways, joined end to end, from the nodes kept.
  std::vector<Ring> rings_of(const std::vector<int64_t>& way_ids, bool& incomplete) const {
    std::vector<NodeIds> member_nodes;
    for (const int64_t id : way_ids) {
      const WayStore::Entry* entry = ways_.find(id);
      if (entry == nullptr) {
        incomplete = true;
        continue;
      }
      member_nodes.push_back(ways_.nodes_of(*entry));
    }
    std::vector<Ring> rings;
    for (const NodeIds& chain : assemble_rings(member_nodes)) {
      Ring ring;
      for (const int64_t node : chain) {
        const osmium::Location* location = locations_.find(node);
        if (location == nullptr) {
          incomplete = true;
          continue;
        }
        ring.push_back(near_.plane().to_plane(location->lat(), location->lon()));
      }
      if (!ring.empty()) rings.push_back(std::move(ring));
    }
    return rings;
  }

  void place_ways_and_relations() {
    locations_.sort_once();  // a file of nodes and relations only never switched to ways
    ways_.sort_once();
    for (PendingFacility& p : pending_) {
      bool incomplete = false;
      const std::vector<Ring> outer = rings_of(p.outer_ways, incomplete);
      const std::vector<Ring> inner = rings_of(p.inner_ways, incomplete);
      OsmFacility& f = p.facility;
      if (p.outer_ways.empty()) {
        result_.warnings.push_back(describe_object(f) +
                                   ": a multipolygon without outer member ways; left out");
        continue;
      }
      if (outer.empty()) {  // no outer member near the grid: a facility far away
        ++result_.facilities_far;
        continue;
      }
      if (incomplete) {
        result_.warnings.push_back(describe_object(f) +
                                   ": some of its ways or nodes are not in the file (or lie "
                                   "far from the grid); placed from the ones that are");
      }
      const Footprint footprint = footprint_of(p, outer, inner);
      f.lat = near_.plane().lat_of(footprint.centroid);
      f.lon = near_.plane().lon_of(footprint.centroid);
      f.footprint_m2 = footprint.area_m2;
      result_.facilities.push_back(std::move(f));
    }
  }

  static std::string describe_object(const OsmFacility& f) {
    return osm_reference(f) + (f.name.empty() ? "" : " '" + f.name + "'");
  }

  // A way's outline is an area only if it is closed; a relation's rings always are meant to
  // be (core/osm/ring_assembly.h).
  Footprint footprint_of(const PendingFacility& p, const std::vector<Ring>& outer,
                         const std::vector<Ring>& inner) const {
    if (p.facility.type == ObjectType::kRelation) return multipolygon_footprint(outer, inner);
    const WayStore::Entry* entry = ways_.find(p.facility.id);
    return entry != nullptr && ways_.closed(*entry) ? ring_footprint(outer.front())
                                                    : vertex_mean(outer);
  }

  const std::string& path_;
  NearGrid near_;
  osmium::thread::Pool pool_;
  osmium::item_type last_type_ = osmium::item_type::node;
  std::vector<PendingFacility> pending_;
  WayStore ways_;
  NodeLocations locations_;
  OsmReadResult result_;
};

bool has_suffix(const std::string& path, std::string_view suffix) {
  return path.size() > suffix.size() && path.ends_with(suffix);
}

void check_input_file(const std::string& path) {
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (!fs::exists(status)) throw UsageError("--osm: '" + path + "' does not exist");
  if (!fs::is_regular_file(status)) throw UsageError("--osm: '" + path + "' is not a file");
  for (const char* suffix : {".osm", ".osm.pbf", ".pbf", ".osm.gz", ".osm.bz2"}) {
    if (has_suffix(path, suffix)) return;
  }
  throw UsageError(std::string("--osm: '") + path +
                   "' is not an OSM extract by its name; allowed: " + supported_osm_suffixes());
}

}  // namespace

const char* supported_osm_suffixes() { return ".osm (XML), .osm.pbf or .pbf, .osm.gz, .osm.bz2"; }

OsmReadResult read_osm_facilities(const std::string& path, const EnvConfig& config, int threads) {
  check_input_file(path);
  const int pool_threads =
      threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  try {
    const osmium::io::File file{path};
    return FacilityReader(path, config, pool_threads).read(file);
  } catch (const UsageError&) {
    throw;
  } catch (const std::exception& e) {
    // libosmium's io_error, xml_error, pbf_error, format_version_error, or a system error.
    throw UsageError("--osm: '" + path + "' is not a readable OSM extract: " + e.what());
  }
}

}  // namespace uavmarl::osm
