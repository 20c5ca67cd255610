/// io/hdf5*: RAII handles, files, groups, attributes, whole and extendible datasets, column
/// tables, and the errors users see when the disk or the path is wrong.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <type_traits>

#include "io/hdf5/hdf5.hpp"

namespace fs = std::filesystem;
using namespace theo::hdf5;

namespace {

/// A fresh directory under the system temp dir, removed with its contents at scope exit.
struct TempDir {
  fs::path path;
  TempDir() {
    static int counter = 0;
    path = fs::temp_directory_path() /
           ("theo-h5-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
  fs::path operator/(const char* name) const { return path / name; }
};

/// Runs `f`, requires it to throw H5Error, and returns the message.
template <class F>
std::string h5_error_text(F&& f) {
  try {
    f();
  } catch (const H5Error& e) {
    return e.what();
  }
  FAIL("no H5Error thrown");
  return {};
}

}  // namespace

TEST_CASE("hdf5: Handle is move-only and closes its identifier", "[hdf5]") {
  static_assert(!std::is_copy_constructible_v<Handle>);
  static_assert(std::is_nothrow_move_constructible_v<Handle>);
  hid_t raw = H5I_INVALID_HID;
  {
    Handle a(H5Screate(H5S_SCALAR));
    raw = a.get();
    REQUIRE(H5Iis_valid(raw) > 0);
    Handle b = std::move(a);
    CHECK_FALSE(a);
    CHECK(b.get() == raw);
  }
  CHECK(H5Iis_valid(raw) <= 0);
}

TEST_CASE("hdf5: attributes round-trip on files, groups and datasets", "[hdf5]") {
  TempDir dir;
  const fs::path path = dir / "attrs.h5";
  const std::string utf8 = "Δv budget — 9.4 km/s";
  {
    File f = File::create(path);
    {  // closed before the file (File::close checks)
      Group g = Group::create(f, "a/b/c");
      CHECK(g.name() == "/a/b/c");
      Dataset d = Dataset::create<double>(g, "x", std::vector<double>{1.0, 2.0}, {"m", "height"});
      for (const Object* o : {static_cast<const Object*>(&f), static_cast<const Object*>(&g),
                              static_cast<const Object*>(&d)}) {
        o->set_attribute("text", utf8);
        o->set_attribute("empty", "");
        o->set_attribute("g0", 9.80665);
        o->set_attribute("seed", std::int64_t{9007199254740993});  // 2^53 + 1: not a double
        o->set_attribute("gains", std::vector<double>{0.5, -1.0, 1e300});
        o->set_attribute("none", std::vector<double>{});
      }
    }
    f.set_attribute("text", "replaced");
    f.close();
  }
  File f = File::open(path, FileMode::read_only);
  const Group g = Group::open(f, "a/b/c");
  const Dataset d = Dataset::open(g, "x");
  CHECK(f.attribute<std::string>("text") == "replaced");
  for (const Object* o : {static_cast<const Object*>(&g), static_cast<const Object*>(&d)})
    CHECK(o->attribute<std::string>("text") == utf8);
  for (const Object* o : {static_cast<const Object*>(&f), static_cast<const Object*>(&g),
                          static_cast<const Object*>(&d)}) {
    CHECK(o->attribute<std::string>("empty").empty());
    CHECK(o->attribute<double>("g0") == 9.80665);
    CHECK(o->attribute<std::int64_t>("seed") == 9007199254740993);
    CHECK(o->attribute<std::vector<double>>("gains") == std::vector<double>{0.5, -1.0, 1e300});
    CHECK(o->attribute<std::vector<double>>("none").empty());
    CHECK(o->has_attribute("g0"));
    CHECK_FALSE(o->has_attribute("nope"));
  }
  CHECK(d.attribute<std::string>("units") == "m");
  CHECK(d.attribute<std::string>("description") == "height");
  CHECK(f.contains("a/b/c/x"));
  CHECK_FALSE(f.contains("a/nope/c"));

  const std::string missing = h5_error_text([&] { (void)g.attribute<double>("nope"); });
  CHECK_THAT(missing, Catch::Contains(path.string() + ": /a/b/c: open attribute 'nope' failed"));
  const std::string not_text = h5_error_text([&] { (void)g.attribute<std::string>("g0"); });
  CHECK_THAT(not_text, Catch::Contains("not a single string"));
  CHECK_THROWS_AS(g.attribute<double>("gains"), H5Error);  // an array is not a single value
}

TEST_CASE("hdf5: whole datasets round-trip every element type", "[hdf5]") {
  TempDir dir;
  const fs::path path = dir / "whole.h5";
  const std::vector<double> t{0.0, 0.5, 1.0, std::numeric_limits<double>::infinity()};
  const std::vector<std::int64_t> ids{-1, 0, std::numeric_limits<std::int64_t>::max()};
  const std::vector<std::int32_t> stage{1, 1, 2, 3};
  const std::vector<std::int8_t> flags{0, 1, 1, 0, -128};
  const std::vector<std::string> labels{"liftoff", "", "MECO — stage 1", "fairing sep"};
  {
    File f = File::create(path);
    {
      Group h = Group::create(f, "history");
      Dataset::create<double>(h, "t_s", t, {"s", "time since liftoff"});
      Dataset::create<std::int64_t>(h, "ids", ids, {"1", "case ids"});
      Dataset::create<std::int32_t>(h, "stage", stage, {"1", "active stage"});
      Dataset::create<std::int8_t>(h, "flags", flags, {"1", "0/1 flags"});
      Dataset::create(h, "events", labels, {"", "event labels"});
      Dataset::create<double>(h, "empty", std::vector<double>{}, {"m", "nothing"});
    }
    f.close();
  }
  const File f = File::open(path, FileMode::read_only);
  const Group h = Group::open(f, "history");
  const Dataset dt = Dataset::open(h, "t_s");
  CHECK(dt.element_type() == ElementType::float64);
  CHECK(dt.read<double>() == t);
  CHECK(dt.attribute<std::string>("units") == "s");
  CHECK(dt.attribute<std::string>("description") == "time since liftoff");
  CHECK(Dataset::open(h, "ids").read<std::int64_t>() == ids);
  CHECK(Dataset::open(h, "stage").element_type() == ElementType::int32);
  CHECK(Dataset::open(h, "stage").read<std::int32_t>() == stage);
  CHECK(Dataset::open(h, "stage").read<double>() == std::vector<double>{1, 1, 2, 3});
  CHECK(Dataset::open(h, "flags").element_type() == ElementType::int8);
  CHECK(Dataset::open(h, "flags").read<std::int8_t>() == flags);
  CHECK(Dataset::open(h, "events").element_type() == ElementType::string);
  CHECK(Dataset::open(h, "events").read_strings() == labels);
  CHECK(Dataset::open(h, "empty").size() == 0);
  CHECK(Dataset::open(h, "empty").read<double>().empty());
}

TEST_CASE("hdf5: dataset_names lists a group's datasets in creation order, not its groups", "[hdf5]") {
  TempDir dir;
  const fs::path path = dir / "names.h5";
  {
    File f = File::create(path);
    {
      Group g = Group::create(f, "runs");
      for (const char* name : {"run", "seed.z", "b", "a"}) {
        Dataset::create<double>(g, name, std::vector<double>{1.0}, {"1", name});
      }
      Group::create(g, "run_0");
      Dataset::create<double>(g, "trajectories", std::vector<double>{2.0}, {"1", "last"});
    }
    f.close();
  }
  const File f = File::open(path, FileMode::read_only);
  CHECK(Group::open(f, "runs").dataset_names() == std::vector<std::string>{"run", "seed.z", "b", "a", "trajectories"});
  CHECK(Group::open(f, "runs/run_0").dataset_names().empty());
  CHECK(f.dataset_names().empty());
}

TEST_CASE("hdf5: extendible datasets append, read ranges and truncate", "[hdf5]") {
  TempDir dir;
  File f = File::create(dir / "ext.h5");
  Dataset d = Dataset::create_extendible(f, "x", ElementType::float64, {10, 4, true},
                                         {"m", "altitude"});
  CHECK(d.size() == 0);
  std::vector<double> all;
  for (int block = 0; block < 3; ++block) {
    std::vector<double> v;
    for (int i = 0; i < 7 + block; ++i) v.push_back(block * 100.0 + i);
    d.append<double>(v);
    all.insert(all.end(), v.begin(), v.end());
  }
  d.append<double>(std::vector<double>{});  // no-op
  REQUIRE(d.size() == 24);
  CHECK(d.read<double>() == all);
  CHECK(d.read<double>(5, 10) == std::vector<double>(all.begin() + 5, all.begin() + 15));
  CHECK(d.read<double>(24, 0).empty());
  const std::string beyond = h5_error_text([&] { (void)d.read<double>(20, 5); });
  CHECK_THAT(beyond, Catch::Contains("/x: read rows [20, 25) failed: only 24 rows stored"));
  CHECK_THROWS_AS(d.append<std::int64_t>(std::vector<std::int64_t>{1}), std::invalid_argument);

  d.truncate(7);
  CHECK(d.read<double>() == std::vector<double>(all.begin(), all.begin() + 7));
  d.truncate(9);  // growing exposes the NaN fill value, never a plausible number
  CHECK(std::isnan(d.read<double>(7, 2)[0]));
  d.truncate(7);
  d.append<double>(std::vector<double>{-1.0});
  CHECK(d.read<double>(7, 1) == std::vector<double>{-1.0});

  Dataset whole = Dataset::create<std::int32_t>(f, "fixed", std::vector<std::int32_t>{1}, {});
  const std::string fixed = h5_error_text([&] { whole.append<std::int32_t>(std::vector<std::int32_t>{2}); });
  CHECK_THAT(fixed, Catch::Contains("/fixed: extend to 2 rows failed"));
}

TEST_CASE("hdf5: extendible datasets carry the requested chunking and filters", "[hdf5]") {
  TempDir dir;
  File f = File::create(dir / "filters.h5");
  const Dataset packed = Dataset::create_extendible(f, "packed", ElementType::int64,
                                                    {256, 6, true}, {"1", "ids"});
  const Handle dcpl = packed.creation_properties();
  REQUIRE(H5Pget_layout(dcpl.get()) == H5D_CHUNKED);
  hsize_t chunk = 0;
  REQUIRE(H5Pget_chunk(dcpl.get(), 1, &chunk) == 1);
  CHECK(chunk == 256);
  REQUIRE(H5Pget_nfilters(dcpl.get()) == 2);
  unsigned flags = 0;
  std::size_t n_values = 1;
  unsigned level = 0;
  CHECK(H5Pget_filter2(dcpl.get(), 0, &flags, &n_values, &level, 0, nullptr, nullptr) ==
        H5Z_FILTER_SHUFFLE);
  n_values = 1;
  CHECK(H5Pget_filter2(dcpl.get(), 1, &flags, &n_values, &level, 0, nullptr, nullptr) ==
        H5Z_FILTER_DEFLATE);
  CHECK(level == 6);

  const Dataset plain = Dataset::create_extendible(f, "plain", ElementType::int8, {64, 0, false},
                                                   {"1", "flags"});
  CHECK(H5Pget_nfilters(plain.creation_properties().get()) == 0);

  const std::string bad_chunk = h5_error_text([&] {
    (void)Dataset::create_extendible(f, "bad", ElementType::float64, {0, 4, true}, {});
  });
  CHECK_THAT(bad_chunk, Catch::Contains("/bad: set chunk size 0 failed"));
  CHECK_THROWS_AS(Dataset::create_extendible(f, "s", ElementType::string, {}, {}),
                  std::invalid_argument);
}

namespace {

const std::vector<ColumnSpec> kColumns{
    {"case_id", ElementType::int64, "1", "case index"},
    {"altitude_m", ElementType::float64, "m", "burnout altitude"},
    {"converged", ElementType::int8, "1", "1 if the case reached orbit"},
};

}  // namespace

TEST_CASE("hdf5: column tables append blocks, reopen for resume and truncate", "[hdf5]") {
  TempDir dir;
  const fs::path path = dir / "table.h5";
  {
    File f = File::create(path);
    {
      ColumnTable t = ColumnTable::create(f, "cases", kColumns, {16, 4, true});
      for (std::int64_t block = 0; block < 5; ++block) {
        std::vector<std::int64_t> id;
        std::vector<double> alt;
        std::vector<std::int8_t> ok;
        for (std::int64_t i = 0; i < 10; ++i) {
          id.push_back(block * 10 + i);
          alt.push_back(1000.0 * static_cast<double>(block * 10 + i));
          ok.push_back(static_cast<std::int8_t>(i % 2));
        }
        t.append(std::vector<ColumnData>{id, alt, ok});
      }
      CHECK(t.rows() == 50);
      CHECK(t.column("altitude_m").read<double>(49, 1) == std::vector<double>{49000.0});
      CHECK_THROWS_AS(t.column("nope"), std::out_of_range);

      const std::vector<std::int64_t> id{1};
      const std::vector<double> alt{1.0, 2.0};
      const std::vector<std::int8_t> ok{1};
      CHECK_THROWS_AS(t.append(std::vector<ColumnData>{id, alt, ok}), std::invalid_argument);
      CHECK_THROWS_AS(t.append(std::vector<ColumnData>{id, ok}), std::invalid_argument);
      CHECK_THROWS_AS(t.append(std::vector<ColumnData>{alt, id, ok}), std::invalid_argument);
      CHECK(t.rows() == 50);  // rejected blocks wrote nothing

      // A crash between columns: one column got 3 more rows than the others.
      Dataset::open(t.group(), "case_id").append<std::int64_t>(std::vector<std::int64_t>{50, 51, 52});
    }
    f.close();
  }
  {
    File f = File::open(path, FileMode::read_write);
    {
      ColumnTable t = ColumnTable::open(f, "cases", kColumns);
      CHECK(t.rows() == 50);
      t.truncate(t.rows());
      CHECK(t.column("case_id").size() == 50);
      CHECK(t.column("case_id").read<std::int64_t>(40, 10).back() == 49);
    }
    f.close();
  }
  const File f = File::open(path, FileMode::read_only);
  std::vector<ColumnSpec> other = kColumns;
  other[1].units = "km";
  CHECK_THAT(h5_error_text([&] { ColumnTable::open(f, "cases", other); }),
             Catch::Contains("/cases: open column table failed: column 'altitude_m' is in 'm', "
                             "expected 'km'"));
  other = kColumns;
  other[2].type = ElementType::int32;
  CHECK_THAT(h5_error_text([&] { ColumnTable::open(f, "cases", other); }),
             Catch::Contains("column 'converged' holds int8, expected int32"));
  other = kColumns;
  other.pop_back();
  CHECK_THAT(h5_error_text([&] { ColumnTable::open(f, "cases", other); }),
             Catch::Contains("unexpected column 'converged'"));
  other = kColumns;
  other.push_back({"apogee_m", ElementType::float64, "m", ""});
  CHECK_THAT(h5_error_text([&] { ColumnTable::open(f, "cases", other); }),
             Catch::Contains("column 'apogee_m' is missing"));
}

TEST_CASE("hdf5: a SWMR writer keeps appending after start_swmr_write", "[hdf5]") {
  TempDir dir;
  const fs::path path = dir / "swmr.h5";
  {
    File f = File::create(path);
    f.set_attribute("engine", "test");
    {
      ColumnTable t = ColumnTable::create(f, "cases", kColumns, {8, 4, true});
      f.start_swmr_write();
      CHECK_THAT(h5_error_text([&] { f.set_attribute("late", 1.0); }),
                 Catch::Contains(": /: write attribute 'late' failed: file is in SWMR write mode"));
      CHECK_THAT(h5_error_text([&] { Group::create(f, "late"); }),
                 Catch::Contains("create group 'late' failed: file is in SWMR write mode"));
      CHECK_THAT(h5_error_text([&] {
                   Dataset::create<double>(f, "late", std::vector<double>{1.0}, {});
                 }),
                 Catch::Contains("create dataset 'late' failed: file is in SWMR write mode"));
      for (std::int64_t i = 0; i < 20; ++i) {
        t.append(std::vector<ColumnData>{std::vector<std::int64_t>{i}, std::vector<double>{1.5 * i},
                                         std::vector<std::int8_t>{1}});
        t.flush();
      }
    }
    f.close();
  }
  {
    File f = File::open(path, FileMode::read_write);  // resume: truncate, then SWMR again
    {
      ColumnTable t = ColumnTable::open(f, "cases", kColumns);
      t.truncate(15);
      f.start_swmr_write();
      t.append(std::vector<ColumnData>{std::vector<std::int64_t>{15}, std::vector<double>{-1.0},
                                       std::vector<std::int8_t>{0}});
    }
    f.close();
  }
  const File r = File::open(path, FileMode::swmr_read);
  ColumnTable back = ColumnTable::open(r, "cases", kColumns);
  back.refresh();
  CHECK(back.rows() == 16);
  CHECK(back.column("altitude_m").read<double>(14, 2) == std::vector<double>{21.0, -1.0});
}

TEST_CASE("hdf5: bad paths and non-HDF5 files give H5Error naming the path", "[hdf5]") {
  TempDir dir;
  const fs::path missing_dir = dir / "no/such/dir/results.h5";
  const std::string no_dir = h5_error_text([&] { File::create(missing_dir); });
  CHECK_THAT(no_dir, Catch::StartsWith(missing_dir.string() + ": /: create file failed"));
  CHECK_THAT(no_dir, Catch::Contains("No such file or directory"));

  CHECK_THAT(h5_error_text([&] { File::create("/proc/theo-x.h5"); }),
             Catch::StartsWith("/proc/theo-x.h5: /: create file failed"));

  const fs::path text = dir / "notes.h5";
  std::ofstream(text) << "this is not HDF5\n";
  for (FileMode mode : {FileMode::read_only, FileMode::read_write, FileMode::swmr_read})
    CHECK_THAT(h5_error_text([&] { File::open(text, mode); }),
               Catch::StartsWith(text.string() + ": /: open file"));
  CHECK_THAT(h5_error_text([&] { File::open(dir / "absent.h5", FileMode::read_only); }),
             Catch::Contains("absent.h5: /: open file read-only failed"));
}

TEST_CASE("hdf5: a full disk gives H5Error, not a crash", "[hdf5]") {
  if (!fs::exists("/dev/full")) return;  // Linux only
  const std::string text = h5_error_text([] {
    File f = File::create("/dev/full");
    ColumnTable t = ColumnTable::create(f, "cases", kColumns, {1024, 4, true});
    const std::vector<double> alt(100000, 1.0);
    const std::vector<std::int64_t> id(100000, 1);
    const std::vector<std::int8_t> ok(100000, 1);
    t.append(std::vector<ColumnData>{id, alt, ok});
    f.close();
  });
  CHECK_THAT(text, Catch::StartsWith("/dev/full: "));
  INFO(text);
  CHECK_THAT(text, Catch::Contains("No space left on device"));
}

TEST_CASE("hdf5: File::close refuses while a group, dataset or attribute of the file is open", "[hdf5]") {
  TempDir dir;
  const fs::path path = dir / "open.h5";
  File f = File::create(path);
  {
    const Group g = Group::create(f, "flight");
    CHECK_THROWS_AS(f.close(), std::logic_error);
    CHECK_THROWS_WITH(f.close(), path.string() + ": File::close() with objects of the file still open: "
                                                 "/flight (group) (a programming error: destroy them "
                                                 "before closing the file)");
    const Dataset d = Dataset::create<double>(g, "time_s", std::vector<double>{0.0, 1.0}, {"s", "time"});
    CHECK_THROWS_WITH(f.close(), Catch::Contains("/flight (group)") && Catch::Contains("/flight/time_s (dataset)"));
    // An attribute held open through the raw C API is named with its object.
    const Handle attr(H5Aopen(d.id(), "units", H5P_DEFAULT));
    REQUIRE(attr);
    CHECK_THROWS_WITH(f.close(), Catch::Contains("/flight/time_s: attribute 'units'"));
  }
  // The refused closes left the file open and flushed; with every object closed it closes.
  CHECK(H5Iis_valid(f.id()) > 0);
  CHECK_NOTHROW(f.close());
  const File r = File::open(path, FileMode::read_only);
  CHECK(Dataset::open(r, "flight/time_s").read<double>(0, 2) == std::vector<double>{0.0, 1.0});
}
