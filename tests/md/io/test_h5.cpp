#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "md/io/h5.hpp"
#include "tests/md/io/scratch_dir.hpp"

namespace haff::md::io::h5 {
namespace {

using test::ScratchDir;

template <class T>
bool bitwise_equal(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

double from_bits(std::uint64_t bits) {
  double d;
  std::memcpy(&d, &bits, sizeof d);
  return d;
}

TEST(H5, NumericDatasetsRoundTripBitForBit) {
  ScratchDir dir;
  const std::vector<double> d{0.1,
                              -0.0,
                              std::numeric_limits<double>::denorm_min(),
                              std::numeric_limits<double>::infinity(),
                              from_bits(0x7ff8000000000123ull),
                              1e308};
  const std::vector<std::int64_t> i{std::numeric_limits<std::int64_t>::min(), -1, 0,
                                    std::numeric_limits<std::int64_t>::max()};
  const std::vector<std::uint64_t> u{0, 1, std::numeric_limits<std::uint64_t>::max()};
  {
    auto f = File::create(dir / "a.h5");
    auto g = f.root().create_group("x/y");
    g.write("d", d);
    g.write("i", i);
    g.write("u", u);
    const std::vector<double> m{1, 2, 3, 4, 5, 6};
    g.write<double>("m", std::span<const double>(m), {2, 3});
    g.write_scalar<double>("s", 2.5);
    g.write<double>("empty", std::span<const double>(), {0});
    f.close();
  }
  auto f = File::open(dir / "a.h5");
  const auto g = f.root().open_group("x/y");
  EXPECT_TRUE(bitwise_equal(g.open_dataset("d").read<double>(), d));
  EXPECT_TRUE(bitwise_equal(g.open_dataset("i").read<std::int64_t>(), i));
  EXPECT_TRUE(bitwise_equal(g.open_dataset("u").read<std::uint64_t>(), u));
  EXPECT_EQ(g.open_dataset("m").shape(), (std::vector<hsize_t>{2, 3}));
  EXPECT_EQ(g.open_dataset("m").read<double>()[5], 6.0);
  EXPECT_TRUE(g.open_dataset("s").shape().empty());
  EXPECT_EQ(g.open_dataset("s").read<double>(), std::vector<double>{2.5});
  EXPECT_EQ(g.open_dataset("empty").size(), 0u);
  EXPECT_TRUE(g.open_dataset("u").holds<std::uint64_t>());
  EXPECT_FALSE(g.open_dataset("u").holds<std::int64_t>());
  EXPECT_FALSE(g.open_dataset("d").holds<std::uint64_t>());
}

TEST(H5, StringsAndAttributes) {
  ScratchDir dir;
  {
    auto f = File::create(dir / "s.h5");
    auto root = f.root();
    root.write_string("text", "τ = 2 (collisions)/N\nline two");
    root.write_string("nothing", "");
    root.write_strings("list", {"periodic", "", "none"});
    root.set_attribute("name", "haff");
    root.set_attribute("empty", "");
    root.set_attribute("boundary", std::vector<std::string>{"periodic", "periodic"});
    root.set_attribute("version", std::span<const std::int64_t>(std::vector<std::int64_t>{1, 1}));
    root.set_attribute("x", 0.25);
    root.set_attribute("x", 0.5);  // replaces
    root.set_attribute("n", std::int64_t{-3});
    root.set_attribute("seed", std::uint64_t{18446744073709551615ull});
    root.set_bool_attribute("flag", true);
    root.set_bool_attribute("flags", std::vector<bool>{true, false});
    root.set_attribute("none", std::span<const double>());
    f.close();
  }
  auto f = File::open(dir / "s.h5");
  auto root = f.root();
  EXPECT_EQ(root.open_dataset("text").read_string(), "τ = 2 (collisions)/N\nline two");
  EXPECT_EQ(root.open_dataset("nothing").read_string(), "");
  EXPECT_EQ(root.open_dataset("list").read_strings(), (std::vector<std::string>{"periodic", "", "none"}));
  EXPECT_TRUE(root.open_dataset("text").is_string());
  EXPECT_EQ(root.string_attribute("name"), "haff");
  EXPECT_EQ(root.string_attribute("empty"), "");
  EXPECT_EQ(root.string_array_attribute("boundary"), (std::vector<std::string>{"periodic", "periodic"}));
  EXPECT_EQ(root.attribute_array<std::int64_t>("version"), (std::vector<std::int64_t>{1, 1}));
  EXPECT_EQ(root.attribute<double>("x"), 0.5);
  EXPECT_EQ(root.attribute<std::int64_t>("n"), -3);
  EXPECT_EQ(root.attribute<std::uint64_t>("seed"), 18446744073709551615ull);
  EXPECT_TRUE(root.bool_attribute("flag"));
  EXPECT_TRUE(root.attribute_array<double>("none").empty());
  EXPECT_TRUE(root.has_attribute("flags"));
  EXPECT_FALSE(root.has_attribute("nope"));
  const auto names = root.attribute_names();
  EXPECT_EQ(names.size(), 10u);
  try {
    (void)root.string_attribute("nope");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("has no attribute \"nope\""), std::string::npos) << e.what();
  }
}

TEST(H5, ExtendibleSeriesGrowRowByRow) {
  ScratchDir dir;
  {
    auto f = File::create(dir / "t.h5");
    auto g = f.root().create_group("position");
    auto value = g.create_series<double>("value", {3, 2});
    auto step = g.create_series<std::int64_t>("step", {});
    EXPECT_EQ(value.shape(), (std::vector<hsize_t>{0, 3, 2}));
    const std::vector<double> two_rows{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
    value.append<double>(two_rows);
    value.append<double>(std::vector<double>{13, 14, 15, 16, 17, 18});
    step.append<std::int64_t>(std::vector<std::int64_t>{0, 10});
    step.append<std::int64_t>(std::vector<std::int64_t>{20});
    EXPECT_THROW(value.append<double>(std::vector<double>{1, 2, 3}), Error);  // not a whole row
    // A large row is chunked within the row, and still appends.
    auto big = g.create_series<double>("big", {100000, 3});
    std::vector<double> row(300000);
    for (std::size_t k = 0; k < row.size(); ++k) row[k] = static_cast<double>(k);
    big.append<double>(row);
    big.append<double>(row);
    f.close();
  }
  auto f = File::open(dir / "t.h5");
  const auto g = f.root().open_group("position");
  const auto v = g.open_dataset("value");
  EXPECT_EQ(v.shape(), (std::vector<hsize_t>{3, 3, 2}));
  const auto all = v.read<double>();
  EXPECT_EQ(all.front(), 1.0);
  EXPECT_EQ(all.back(), 18.0);
  EXPECT_EQ(g.open_dataset("step").read<std::int64_t>(), (std::vector<std::int64_t>{0, 10, 20}));
  const auto big = g.open_dataset("big").read<double>();
  ASSERT_EQ(big.size(), 600000u);
  EXPECT_EQ(big[300000 + 299999], 299999.0);
}

// Datasets above a few kB are stored compressed with filters every HDF5 (and h5py) has, read back
// bit for bit; small ones stay contiguous; a series' chunk never holds more rows than it expects.
TEST(H5, LargeDatasetsCompressedSmallOnesContiguousChunksSizedToTheData) {
  ScratchDir dir;
  std::vector<double> big(5000), small(10);
  for (std::size_t k = 0; k < big.size(); ++k) big[k] = std::sin(static_cast<double>(k)) * 1e3 + 1.0 / (1.0 + k);
  for (std::size_t k = 0; k < small.size(); ++k) small[k] = static_cast<double>(k) / 3.0;
  {
    auto f = File::create(dir / "c.h5");
    const auto root = f.root();
    EXPECT_TRUE(root.write<double>("big", big, {1000, 5}).is_compressed());
    EXPECT_FALSE(root.write("small", small).is_compressed());
    const auto frames = root.create_series<double>("frames", {2000, 3}, 3, true);
    EXPECT_TRUE(frames.is_compressed());
    std::vector<double> frame(6000);
    for (std::size_t k = 0; k < frame.size(); ++k) frame[k] = 0.5 * static_cast<double>(k);
    for (int i = 0; i < 3; ++i) frames.append<double>(frame);
    const auto steps = root.create_series<std::int64_t>("steps", {}, 3);
    EXPECT_FALSE(steps.is_compressed());
    steps.append<std::int64_t>(std::vector<std::int64_t>{1, 2, 3});
    f.close();
  }
  auto f = File::open(dir / "c.h5");
  const auto root = f.root();
  EXPECT_EQ(root.open_dataset("big").read<double>(), big);
  EXPECT_EQ(root.open_dataset("small").read<double>(), small);
  EXPECT_EQ(root.open_dataset("frames").shape(), (std::vector<hsize_t>{3, 2000, 3}));
  EXPECT_EQ(root.open_dataset("frames").read<double>().back(), 0.5 * 5999);
  // The chunks of the 3-frame series hold 3 frames (not the 21 a 1 MiB chunk would take), and
  // those of its 3 steps 3 values (not 4096).
  for (const auto& [name, rows] : {std::pair<std::string, hsize_t>{"frames", 3}, {"steps", 3}}) {
    Handle plist(H5Dget_create_plist(root.open_dataset(name).id()), H5Pclose);
    std::vector<hsize_t> chunk(3);
    ASSERT_GE(H5Pget_chunk(plist.get(), 3, chunk.data()), 1) << name;
    EXPECT_EQ(chunk[0], rows) << name;
  }
  // The file holds less than the data: the compressed frames are smaller than 144 kB.
  EXPECT_LT(std::filesystem::file_size(dir / "c.h5"), 5000 * 8 + 3 * 6000 * 8);
}

TEST(H5, GroupsLinksAndCopies) {
  ScratchDir dir;
  {
    auto f = File::create(dir / "g.h5");
    auto root = f.root();
    auto pos = root.create_group("particles/all/position");
    pos.write("step", std::vector<std::int64_t>{1, 2});
    root.hard_link("particles/all/position/step", "particles/all/box/edges/step");
    EXPECT_TRUE(root.exists("particles/all/box/edges/step"));
    EXPECT_FALSE(root.exists("particles/none/x"));
    EXPECT_TRUE(root.is_group("particles/all"));
    EXPECT_FALSE(root.is_group("particles/all/position/step"));
    EXPECT_TRUE(root.is_dataset("particles/all/position/step"));
    EXPECT_EQ(root.open_group("particles/all").children(), (std::vector<std::string>{"box", "position"}));
    EXPECT_THROW(root.create_group("particles"), Error);  // exists
    EXPECT_NO_THROW(root.require_group("particles"));
    auto other = File::create(dir / "h.h5");
    root.copy("particles", other.root(), "copied/particles");
    other.close();
    f.close();
  }
  auto f = File::open(dir / "h.h5");
  const auto root = f.root();
  EXPECT_EQ(root.open_dataset("copied/particles/all/box/edges/step").read<std::int64_t>(),
            (std::vector<std::int64_t>{1, 2}));
  // The hard link survived the copy: one object with two names.
  H5O_info_t a, b;
  ASSERT_GE(H5Oget_info_by_name2(root.id(), "copied/particles/all/box/edges/step", &a, H5O_INFO_BASIC, H5P_DEFAULT), 0);
  ASSERT_GE(H5Oget_info_by_name2(root.id(), "copied/particles/all/position/step", &b, H5O_INFO_BASIC, H5P_DEFAULT), 0);
  EXPECT_EQ(a.rc, 2u);
  EXPECT_EQ(a.addr, b.addr);
}

TEST(H5, FailuresNameTheFileAndObject) {
  ScratchDir dir;
  try {
    File::open(dir / "missing.h5");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.h5: no such file"), std::string::npos) << e.what();
  }
  { auto f = File::create(dir / "x.h5"); }
  try {
    File::create(dir / "x.h5");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create " + (dir / "x.h5").string()), std::string::npos) << e.what();
  }
  { std::ofstream(dir / "text.h5") << "not hdf5"; }
  EXPECT_THROW(File::open(dir / "text.h5"), Error);
  auto f = File::open(dir / "x.h5");
  try {
    (void)f.root().open_dataset("observables/temperature/value");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("x.h5:/ has no dataset \"observables/temperature/value\""), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace haff::md::io::h5
