/// Hidden test cases (not run by ctest directly) that write HDF5 files for
/// tests/test_hdf5_clients.py, which checks them with h5py and h5dump. Each writes to the path in
/// environment variable THEO_H5_FIXTURE; the expected values are restated in the Python test.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "io/hdf5/hdf5.hpp"

using namespace theo::hdf5;

namespace {

std::string fixture_path() {
  const char* path = std::getenv("THEO_H5_FIXTURE");
  if (path == nullptr) FAIL("set THEO_H5_FIXTURE to the file to write");
  return path;
}

}  // namespace

TEST_CASE("hdf5 fixture: a file for client tools", "[.fixture]") {
  File f = File::create(fixture_path());
  f.set_attribute("title", "THEO fixture — Δv");
  f.set_attribute("seed", std::int64_t{42});
  f.set_attribute("g0_m_s2", 9.80665);
  f.set_attribute("weights", std::vector<double>{0.25, 0.5, 0.25});

  {  // every object closes before the file does (File::close checks)
    Group history = Group::create(f, "history");
    history.set_attribute("vehicle", "two-stage demo");
    std::vector<double> t;
    std::vector<std::int32_t> stage;
    std::vector<std::int8_t> staged;
    std::vector<std::int64_t> ids;
    for (int i = 0; i < 100; ++i) {
      t.push_back(0.1 * i);
      stage.push_back(i < 50 ? 1 : 2);
      staged.push_back(i < 50 ? 0 : 1);
      ids.push_back(1'000'000'000'000 + i);
    }
    Dataset::create<double>(history, "t_s", t, {"s", "time since liftoff"});
    Dataset::create<std::int32_t>(history, "stage", stage, {"1", "active stage"});
    Dataset::create<std::int8_t>(history, "staged", staged, {"1", "1 after first staging"});
    Dataset::create<std::int64_t>(history, "ids", ids, {"1", "sample ids"});
    Dataset::create(history, "events", std::vector<std::string>{"liftoff", "MECO — 1", "burnout"},
                    {"", "event labels"});
  }
  {
    const std::vector<ColumnSpec> columns{
        {"case_id", ElementType::int64, "1", "case index"},
        {"altitude_m", ElementType::float64, "m", "burnout altitude"},
        {"stage", ElementType::int32, "1", "stages used"},
        {"converged", ElementType::int8, "1", "1 if converged"},
    };
    ColumnTable cases = ColumnTable::create(f, "cases", columns, {128, 4, true});
    for (std::int64_t block = 0; block < 10; ++block) {
      std::vector<std::int64_t> id;
      std::vector<double> alt;
      std::vector<std::int32_t> st;
      std::vector<std::int8_t> ok;
      for (std::int64_t i = block * 100; i < (block + 1) * 100; ++i) {
        id.push_back(i);
        alt.push_back(10.5 * static_cast<double>(i));
        st.push_back(static_cast<std::int32_t>(i % 3));
        ok.push_back(static_cast<std::int8_t>(i % 2));
      }
      cases.append(std::vector<ColumnData>{id, alt, st, ok});
    }
  }
  f.close();
}

TEST_CASE("hdf5 fixture: a slow SWMR writer", "[.swmr_writer]") {
  File f = File::create(fixture_path());
  const std::vector<ColumnSpec> columns{
      {"case_id", ElementType::int64, "1", "case index"},
      {"value_m", ElementType::float64, "m", "0.5 * case_id"},
  };
  {
    ColumnTable cases = ColumnTable::create(f, "cases", columns, {64, 4, true});
    f.start_swmr_write();
    for (std::int64_t block = 0; block < 20; ++block) {
      std::vector<std::int64_t> id;
      std::vector<double> value;
      for (std::int64_t i = block * 50; i < (block + 1) * 50; ++i) {
        id.push_back(i);
        value.push_back(0.5 * static_cast<double>(i));
      }
      cases.append(std::vector<ColumnData>{id, value});
      cases.flush();
      std::this_thread::sleep_for(std::chrono::milliseconds(150));
    }
  }
  f.close();
}
