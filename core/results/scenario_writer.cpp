#include "core/results/scenario_writer.h"

#include "core/io/attribute.h"
#include "core/io/group.h"
#include "core/io/table_io.h"

namespace uavmarl {
namespace {

h5::Table facility_table(const std::vector<Facility>& facilities) {
  h5::Table table;
  auto& name = table.add_column<std::string>("name");
  auto& lat = table.add_column<double>("lat");
  auto& lon = table.add_column<double>("lon");
  auto& x = table.add_column<int32_t>("x");
  auto& y = table.add_column<int32_t>("y");
  for (const Facility& f : facilities) {
    name.push_back(f.name);
    lat.push_back(f.lat);
    lon.push_back(f.lon);
    x.push_back(f.cell.x);
    y.push_back(f.cell.y);
  }
  return table;
}

}  // namespace

void write_scenario(h5::File& file, const Scenario& scenario) {
  const h5::Group group = h5::create_group(file, "scenario");
  h5::write_int_attr(group, "grid_width", scenario.width());
  h5::write_int_attr(group, "grid_height", scenario.height());
  h5::write_double_attr(group, "cell_m", scenario.cell_m());
  h5::write_string_attr(group, "source", scenario.origin());
  h5::write_table(group, "depots", facility_table(scenario.depots()));
  h5::Table clinics = facility_table(scenario.clinics());
  auto& source = clinics.add_column<int32_t>("source_depot");
  for (int c = 0; c < static_cast<int>(scenario.clinics().size()); ++c) {
    source.push_back(scenario.source_depot(c));
  }
  h5::write_table(group, "clinics", clinics);
}

}  // namespace uavmarl
