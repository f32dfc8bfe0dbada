// The promise of results/README.md, checked with the readers users have: h5py + pandas read a
// written table into a clean frame, with bool and string columns where they belong.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/io/attribute.h"
#include "core/io/file.h"
#include "core/io/table_io.h"
#include "tests/support/programs.h"
#include "tests/support/scratch_dir.h"

namespace uavmarl::h5 {
namespace {

constexpr const char* kPython = "/usr/bin/python3";

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(PandasRead, WrittenTableIsACleanDataFrame) {
  UAVMARL_REQUIRE_TOOLS({"python3"}, {"h5py", "pandas"});
  const test::ScratchDir dir;
  const auto h5_path = dir / "run.h5";
  const auto out_path = dir / "frame.txt";
  {
    File file = File::create(h5_path);
    write_string_attr(file, "algorithm", "ppo");
    Table table;
    table.add_column<std::int64_t>("episode");
    table.add_column<std::int8_t>("fleet");
    table.add_column<std::int16_t>("clinics");
    table.add_column<std::int32_t>("seed");
    table.add_column<std::uint8_t>("depot");
    table.add_column<float>("return");
    table.add_column<double>("mission_time_s");
    table.add_column<bool>("success");
    table.add_column<std::string>("policy");
    for (int i = 0; i < 5; ++i)
      table.add_row(i, 4, 12, 1000 + i, 2, -1.5 * i, 60.0 * i, i % 2 == 0, "ppo");
    write_table(file, "eval/episodes", table);
  }
  const std::string script =
      "import h5py, pandas\n"
      "f = h5py.File('" +
      h5_path.string() +
      "', 'r')\n"
      "df = pandas.DataFrame(f['eval/episodes'][:])\n"
      "with open('" +
      out_path.string() +
      "', 'w') as out:\n"
      "    out.write('%d %d\\n' % df.shape)\n"
      "    out.write(','.join(df.columns) + '\\n')\n"
      "    out.write(','.join(str(t) for t in df.dtypes) + '\\n')\n"
      "    out.write('%s %s %s\\n' % (df['success'].sum(), df['policy'][0].decode(), "
      "f.attrs['algorithm']))\n";
  const std::string command = std::string(kPython) + " -c \"" + script + "\"";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  EXPECT_EQ(read_text(out_path),
            "5 9\n"
            "episode,fleet,clinics,seed,depot,return,mission_time_s,success,policy\n"
            "int64,int8,int16,int32,uint8,float32,float64,bool,object\n"
            "3 ppo ppo\n");
}

}  // namespace
}  // namespace uavmarl::h5
