#include "core/osm/city_file.h"

#include "core/io/atomic_file.h"
#include "core/io/text_output.h"

namespace uavmarl::osm {

CityFile write_city_file(const OsmImportRequest& request, const EnvConfig& config,
                         const std::string& out_path, h5::ExistingFile existing) {
  // An existing --out (without --overwrite) or an unwritable folder is refused before the
  // extract is read, which can take seconds.
  h5::prepare_output_path(out_path, existing);
  CityFile city{import_osm(request, config), nullptr};
  const std::string csv = import_csv(city.import, request, config);
  city.scenario = Scenario::from_csv(csv, out_path, config);
  io::write_text_atomically(out_path, csv, existing);
  return city;
}

}  // namespace uavmarl::osm
