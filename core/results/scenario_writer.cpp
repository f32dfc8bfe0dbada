#include "core/results/scenario_writer.h"

#include "core/io/attribute.h"
#include "core/io/group.h"
#include "core/io/row_columns.h"
#include "core/io/table_io.h"

namespace uavmarl {
namespace {

// /scenario/depots and /scenario/clinics, which add source_depot.
const h5::RowColumns<Facility>& facility_columns() {
  static const h5::RowColumns<Facility> columns =
      h5::RowColumns<Facility>()
          .add<std::string>("name", "as in the scenario file", &Facility::name)
          .add<double>("lat", "latitude, degrees", &Facility::lat)
          .add<double>("lon", "longitude, degrees", &Facility::lon)
          .add<int32_t>("x", "grid cell column", [](const Facility& f) { return f.cell.x; })
          .add<int32_t>("y", "grid cell row", [](const Facility& f) { return f.cell.y; });
  return columns;
}

}  // namespace

void write_scenario(h5::File& file, const Scenario& scenario) {
  const h5::Group group = h5::create_group(file, "scenario");
  h5::write_int_attr(group, "grid_width", scenario.width());
  h5::write_int_attr(group, "grid_height", scenario.height());
  h5::write_double_attr(group, "cell_m", scenario.cell_m());
  h5::write_string_attr(group, "source", scenario.origin());
  h5::write_table(group, "depots", facility_columns().table(scenario.depots()));
  h5::Table clinics = facility_columns().table(scenario.clinics());
  auto& source = clinics.add_column<int32_t>("source_depot");  // the depot that restocks it
  for (int c = 0; c < static_cast<int>(scenario.clinics().size()); ++c) {
    source.push_back(scenario.source_depot(c));
  }
  h5::write_table(group, "clinics", clinics);
}

}  // namespace uavmarl
