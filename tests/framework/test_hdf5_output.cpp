#include <gtest/gtest.h>
#include <hdf5.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "thicket/framework/hdf5_output.hpp"

namespace thicket {
namespace {

namespace fs = std::filesystem;

// A fresh directory per test, removed afterwards.
class Hdf5OutputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    directory_ = fs::temp_directory_path() /
                 ("thicket_hdf5_" + std::to_string(::getpid()) + "_" + test->name());
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }

  [[nodiscard]] std::string file(const std::string& name) const { return (directory_ / name).string(); }

 private:
  fs::path directory_;
};

std::string file_contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream contents;
  contents << in.rdbuf();
  return contents.str();
}

// The message of the std::runtime_error `action` throws ("" if it throws none).
template <typename Action>
std::string runtime_error_of(Action action) {
  try {
    action();
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

TEST_F(Hdf5OutputTest, ReadsBackEverythingASinkWrote) {
  const std::string path = file("run.h5");
  // More entries than one chunk (256 rows), so extension across chunks is exercised.
  constexpr int series_length = 600;
  constexpr int row_count = 300;
  const std::string scene_text = "seed: 7\nname: \"Schergeschwindigkeit \xC3\xBC\"\n";
  {
    Hdf5Output output(path, Hdf5Output::Mode::create_new);
    Sink& root = output.root();
    root.set_attribute("format", std::string_view("thicket-run"));
    root.set_attribute("format_version", std::int64_t{1});
    root.set_attribute("seed", std::int64_t{-42});
    root.set_attribute("scale", 0.125);
    root.write_text("scene", scene_text);

    Sink& observer = root.group("observers").group("rheology");
    for (int k = 0; k < series_length; ++k) {
      observer.append("strain", 0.5 * k);
    }
    for (int k = 0; k < row_count; ++k) {
      const std::vector<double> row = {1.0 * k, -2.0 * k, 0.25 * k};
      observer.append_row("histogram", row);
    }
    Sink& final_state = root.group("final");
    const std::vector<double> positions = {0.1, 0.2, 0.3, 1.1, 1.2, 1.3};
    final_state.write("position", positions, {2, 3});
    const std::vector<std::int64_t> ids = {4, 3, 2, 1};
    final_state.write("id", ids, {4});
    const std::vector<double> strain = {2.5};
    final_state.write("strain", strain, {});
    final_state.write("stretch", std::span<const double>(), {0, 3});
    output.flush();
  }

  const Hdf5Input input(path);
  EXPECT_EQ(input.attribute_text("/", "format"), "thicket-run");
  EXPECT_EQ(input.attribute_real("/", "format_version"), 1.0);
  EXPECT_EQ(input.attribute_real("/", "seed"), -42.0);
  EXPECT_EQ(input.attribute_real("/", "scale"), 0.125);
  EXPECT_EQ(input.read_text("/scene"), scene_text);

  std::vector<std::size_t> shape;
  const std::vector<double> strain_series = input.read_reals("/observers/rheology/strain", &shape);
  ASSERT_EQ(shape, (std::vector<std::size_t>{series_length}));
  for (int k = 0; k < series_length; ++k) {
    EXPECT_EQ(strain_series[static_cast<std::size_t>(k)], 0.5 * k);  // exact: float64 both ways
  }
  const std::vector<double> histogram = input.read_reals("/observers/rheology/histogram", &shape);
  ASSERT_EQ(shape, (std::vector<std::size_t>{row_count, 3}));
  for (int k = 0; k < row_count; ++k) {
    const auto row = static_cast<std::size_t>(k);
    EXPECT_EQ(histogram[3 * row], 1.0 * k);
    EXPECT_EQ(histogram[3 * row + 1], -2.0 * k);
    EXPECT_EQ(histogram[3 * row + 2], 0.25 * k);
  }

  const std::vector<Vec3> positions = input.read_vectors("/final/position");
  ASSERT_EQ(positions.size(), 2u);
  EXPECT_EQ(positions[0], Vec3(0.1, 0.2, 0.3));
  EXPECT_EQ(positions[1], Vec3(1.1, 1.2, 1.3));
  EXPECT_EQ(input.read_integers("final/id", &shape), (std::vector<std::int64_t>{4, 3, 2, 1}));
  EXPECT_EQ(shape, (std::vector<std::size_t>{4}));
  EXPECT_EQ(input.read_reals("/final/strain", &shape), (std::vector<double>{2.5}));
  EXPECT_TRUE(shape.empty());
  EXPECT_TRUE(input.read_vectors("/final/stretch").empty());
  // Integers convert to reals on reading.
  EXPECT_EQ(input.read_reals("/final/id"), (std::vector<double>{4, 3, 2, 1}));
}

TEST_F(Hdf5OutputTest, ExistsFollowsNestedPaths) {
  const std::string path = file("run.h5");
  {
    Hdf5Output output(path, Hdf5Output::Mode::create_new);
    output.root().group("observers").group("z").append("strain", 1.0);
    output.root().group("final");
  }
  const Hdf5Input input(path);
  EXPECT_TRUE(input.exists("/"));
  EXPECT_TRUE(input.exists("/observers/z/strain"));
  EXPECT_TRUE(input.exists("observers/z"));
  EXPECT_TRUE(input.exists("/final"));
  EXPECT_FALSE(input.exists("/final/position"));
  EXPECT_FALSE(input.exists("/missing/position"));
  EXPECT_FALSE(input.exists("/observers/z/strain/below_a_dataset"));
}

TEST_F(Hdf5OutputTest, GroupReferencesStayValidAndReopenTheSameGroup) {
  const std::string path = file("run.h5");
  {
    Hdf5Output output(path, Hdf5Output::Mode::create_new);
    Sink& first = output.root().group("a");
    for (int k = 0; k < 50; ++k) {
      output.root().group("sibling_" + std::to_string(k));  // many insertions after `first`
    }
    first.append("x", 1.0);
    Sink& again = output.root().group("a");
    EXPECT_EQ(&again, &first);
    again.append("x", 2.0);
  }
  EXPECT_EQ(Hdf5Input(path).read_reals("/a/x"), (std::vector<double>{1.0, 2.0}));
}

TEST_F(Hdf5OutputTest, WriteReplacesDatasetsAndAttributes) {
  const std::string path = file("run.h5");
  {
    Hdf5Output output(path, Hdf5Output::Mode::create_new);
    Sink& root = output.root();
    const std::vector<double> first = {1, 2, 3, 4};
    const std::vector<double> second = {5, 6, 7, 8};
    const std::vector<double> third = {9, 10, 11};
    root.write("same_shape", first, {2, 2});
    root.write("same_shape", second, {2, 2});
    root.write("new_shape", first, {4});
    root.write("new_shape", third, {3});
    const std::vector<std::int64_t> integers = {1, 2, 3};
    root.write("new_type", first, {4});
    root.write("new_type", integers, {3});
    root.append("was_series", 1.0);
    root.write("was_series", third, {3});
    root.write_text("text", "first");
    root.write_text("text", "second");
    root.set_attribute("status", std::string_view("running"));
    root.set_attribute("status", std::string_view("complete"));
    root.set_attribute("number", std::int64_t{3});
    root.set_attribute("number", 0.5);
  }
  const Hdf5Input input(path);
  std::vector<std::size_t> shape;
  EXPECT_EQ(input.read_reals("same_shape", &shape), (std::vector<double>{5, 6, 7, 8}));
  EXPECT_EQ(shape, (std::vector<std::size_t>{2, 2}));
  EXPECT_EQ(input.read_reals("new_shape", &shape), (std::vector<double>{9, 10, 11}));
  EXPECT_EQ(shape, (std::vector<std::size_t>{3}));
  EXPECT_EQ(input.read_integers("new_type"), (std::vector<std::int64_t>{1, 2, 3}));
  EXPECT_EQ(input.read_reals("was_series"), (std::vector<double>{9, 10, 11}));
  EXPECT_EQ(input.read_text("text"), "second");
  EXPECT_EQ(input.attribute_text("/", "status"), "complete");
  EXPECT_EQ(input.attribute_real("/", "number"), 0.5);
}

TEST_F(Hdf5OutputTest, RejectsInconsistentWrites) {
  Hdf5Output output(file("run.h5"), Hdf5Output::Mode::create_new);
  Sink& root = output.root();
  const std::vector<double> three = {1, 2, 3};
  const std::vector<double> two = {1, 2};
  root.append_row("rows", three);
  EXPECT_THROW(root.append_row("rows", two), std::invalid_argument);
  EXPECT_THROW(root.append("rows", 1.0), std::invalid_argument);
  EXPECT_THROW(root.append_row("empty_row", std::span<const double>()), std::invalid_argument);
  root.append("values", 1.0);
  EXPECT_THROW(root.append_row("values", three), std::invalid_argument);
  EXPECT_THROW(root.write("wrong_shape", three, {2, 2}), std::invalid_argument);
  EXPECT_THROW(root.group("a/b"), std::invalid_argument);
  EXPECT_THROW(root.append("a/b", 1.0), std::invalid_argument);
  EXPECT_THROW(root.write("", three, {3}), std::invalid_argument);

  root.group("observers");
  EXPECT_THROW(root.write("observers", three, {3}), std::runtime_error);
  EXPECT_THROW(root.append("observers", 1.0), std::runtime_error);
  root.write("fixed", three, {3});
  EXPECT_THROW(root.append("fixed", 1.0), std::runtime_error);  // not an extendable series
  const std::string message = runtime_error_of([&] { root.group("fixed"); });
  EXPECT_NE(message.find("run.h5"), std::string::npos) << message;
  EXPECT_NE(message.find("/fixed"), std::string::npos) << message;
}

TEST_F(Hdf5OutputTest, CreateNewRefusesAnExistingFileAndLeavesItUntouched) {
  const std::string path = file("precious.h5");
  {
    std::ofstream existing(path, std::ios::binary);
    existing << "results of last week";
  }
  const std::string message =
      runtime_error_of([&] { Hdf5Output output(path, Hdf5Output::Mode::create_new); });
  EXPECT_EQ(message, "output file " + path + " exists; pass --overwrite or choose another -o");
  EXPECT_EQ(file_contents(path), "results of last week");
}

TEST_F(Hdf5OutputTest, OverwriteReplacesAnExistingFile) {
  const std::string path = file("run.h5");
  {
    Hdf5Output output(path, Hdf5Output::Mode::create_new);
    output.root().append("old", 1.0);
  }
  {
    Hdf5Output output(path, Hdf5Output::Mode::overwrite);
    output.root().append("new", 2.0);
  }
  const Hdf5Input input(path);
  EXPECT_FALSE(input.exists("/old"));
  EXPECT_EQ(input.read_reals("/new"), (std::vector<double>{2.0}));
}

TEST_F(Hdf5OutputTest, OverwriteRefusesAFileAnotherProcessHoldsAndLeavesItUntouched) {
  const std::string path = file("running.h5");
  {
    std::ofstream existing(path, std::ios::binary);
    existing << "a run still writing";
  }
  // What HDF5 does in the run that writes it: an exclusive flock on the file. flock locks
  // belong to an open file description, so this one conflicts with the output's own open.
  const int writer = ::open(path.c_str(), O_RDONLY);
  ASSERT_GE(writer, 0);
  ASSERT_EQ(::flock(writer, LOCK_EX | LOCK_NB), 0);
  const std::string message = runtime_error_of([&] { Hdf5Output output(path, Hdf5Output::Mode::overwrite); });
  ::close(writer);
  EXPECT_NE(message.find("is open in another process"), std::string::npos) << message;
  EXPECT_NE(message.find("nothing was changed"), std::string::npos) << message;
  EXPECT_EQ(file_contents(path), "a run still writing");
  // Nothing is left beside it either.
  EXPECT_EQ(std::distance(fs::directory_iterator(fs::path(path).parent_path()), fs::directory_iterator()), 1);
}

TEST_F(Hdf5OutputTest, AFileTakesItsNameOnlyOnceItExistsAndLeavesNothingBeside) {
  const std::string path = file("run.h5");
  {
    Hdf5Output output(path, Hdf5Output::Mode::create_new);
    output.root().append("series", 1.0);
    output.flush();
    EXPECT_TRUE(fs::exists(path));  // readable under its name while the run writes
  }
  {
    Hdf5Output output(path, Hdf5Output::Mode::overwrite);
    output.root().append("series", 2.0);
  }
  EXPECT_EQ(Hdf5Input(path).read_reals("/series"), (std::vector<double>{2.0}));
  EXPECT_EQ(std::distance(fs::directory_iterator(fs::path(path).parent_path()), fs::directory_iterator()), 1);
}

// A checkpoint is written beside its name: until commit() the previous one stays whole, and a
// staged file given up (a write failed) leaves nothing behind.
TEST_F(Hdf5OutputTest, AStagedFileTakesItsNameOnlyAtCommit) {
  const std::string path = file("run.checkpoint.h5");
  {
    Hdf5Output first(path, Hdf5Output::Mode::staged);
    first.root().set_attribute("step", std::int64_t{1});
    first.commit();
  }
  {
    Hdf5Output second(path, Hdf5Output::Mode::staged);
    second.root().set_attribute("step", std::int64_t{2});
    second.flush();
    EXPECT_EQ(Hdf5Input(path).attribute_real("/", "step"), 1.0) << "the old checkpoint changed before the commit";
  }  // destroyed without commit
  EXPECT_EQ(Hdf5Input(path).attribute_real("/", "step"), 1.0);
  EXPECT_EQ(std::distance(fs::directory_iterator(fs::path(path).parent_path()), fs::directory_iterator{}), 1)
      << "a staged file given up was left beside its name";
  {
    Hdf5Output third(path, Hdf5Output::Mode::staged);
    third.root().set_attribute("step", std::int64_t{3});
    third.commit();
  }
  EXPECT_EQ(Hdf5Input(path).attribute_real("/", "step"), 3.0);
}

// A resumed run reopens its file, cuts each series back to the rows its checkpoint recorded and
// drops the series begun after it, then appends where the checkpoint stood.
TEST_F(Hdf5OutputTest, AResumedFileIsCutBackToItsCheckpointAndContinues) {
  const std::string path = file("run.h5");
  std::vector<SeriesExtent> at_checkpoint;
  {
    Hdf5Output output(path, Hdf5Output::Mode::create_new);
    Sink& group = output.root().group("observers").group("a");
    for (int k = 0; k < 3; ++k) group.append("x", k);
    const double row[2] = {1.0, 2.0};
    group.append_row("rows", row);
    output.flush();
    at_checkpoint = output.series_extents("/observers");
    for (int k = 3; k < 5; ++k) group.append("x", k);
    group.append_row("rows", row);
    group.append("late", 7.0);
    output.flush();
  }
  ASSERT_EQ(at_checkpoint.size(), 2u);
  EXPECT_EQ(at_checkpoint[0].dataset, "/observers/a/rows");
  EXPECT_EQ(at_checkpoint[0].rows, 1u);
  EXPECT_EQ(at_checkpoint[1].dataset, "/observers/a/x");
  EXPECT_EQ(at_checkpoint[1].rows, 3u);
  {
    Hdf5Output output(path, Hdf5Output::Mode::resume);
    output.restore_series_extents("/observers", at_checkpoint);
    output.root().group("observers").group("a").append("x", 30.0);
    output.flush();
  }
  {
    const Hdf5Input input(path);
    EXPECT_EQ(input.read_reals("/observers/a/x"), (std::vector<double>{0.0, 1.0, 2.0, 30.0}));
    std::vector<std::size_t> shape;
    (void)input.read_reals("/observers/a/rows", &shape);
    EXPECT_EQ(shape, (std::vector<std::size_t>{1, 2}));
    EXPECT_FALSE(input.exists("/observers/a/late"));
  }

  // A series shorter than its checkpoint says (a damaged or foreign file) is refused, and the
  // file is left as it was.
  {
    Hdf5Output output(path, Hdf5Output::Mode::resume);
    EXPECT_THROW(output.restore_series_extents("/observers", {{"/observers/a/x", 10}}), std::runtime_error);
  }
  EXPECT_TRUE(Hdf5Input(path).exists("/observers/a/rows")) << "a refused resume changed the file";
}

TEST_F(Hdf5OutputTest, WritesTheFormatThatH5pyAndOldReadersExpect) {
  const std::string path = file("run.h5");
  {
    Hdf5Output output(path, Hdf5Output::Mode::create_new);
    output.root().append("series", 1.0);
    output.root().set_attribute("status", std::string_view("running"));
  }
  // Checked with the HDF5 C API directly, independently of Hdf5Input.
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  H5F_info2_t info;
  ASSERT_GE(H5Fget_info2(file, &info), 0);
  // Superblock version 0 is the earliest format; versions >= 3 carry the "open for writing"
  // flag that makes a killed run's file unreadable without h5clear.
  EXPECT_EQ(info.super.version, 0u);

  const hid_t dataset = H5Dopen2(file, "/series", H5P_DEFAULT);
  const hid_t type = H5Dget_type(dataset);
  EXPECT_EQ(H5Tget_class(type), H5T_FLOAT);
  EXPECT_EQ(H5Tget_size(type), 8u);
  const hid_t space = H5Dget_space(dataset);
  hsize_t dims[1] = {0};
  hsize_t max_dims[1] = {0};
  ASSERT_EQ(H5Sget_simple_extent_ndims(space), 1);
  H5Sget_simple_extent_dims(space, dims, max_dims);
  EXPECT_EQ(dims[0], 1u);
  EXPECT_EQ(max_dims[0], H5S_UNLIMITED);

  const hid_t attribute = H5Aopen(file, "status", H5P_DEFAULT);
  const hid_t attribute_type = H5Aget_type(attribute);
  EXPECT_EQ(H5Tget_class(attribute_type), H5T_STRING);
  EXPECT_GT(H5Tis_variable_str(attribute_type), 0);
  EXPECT_EQ(H5Tget_cset(attribute_type), H5T_CSET_UTF8);
  H5Tclose(attribute_type);
  H5Aclose(attribute);
  H5Sclose(space);
  H5Tclose(type);
  H5Dclose(dataset);
  H5Fclose(file);
}

TEST_F(Hdf5OutputTest, InputConvertsForeignTypesAndFixedLengthText) {
  const std::string path = file("foreign.h5");
  {
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    const hsize_t dims[1] = {3};
    const hid_t space = H5Screate_simple(1, dims, nullptr);
    const std::int32_t small_integers[3] = {-1, 0, 7};
    const hid_t integers = H5Dcreate2(file, "int32", H5T_STD_I32BE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(integers, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, small_integers);
    const float whole_floats[3] = {2.0f, -3.0f, 0.0f};
    const hid_t floats = H5Dcreate2(file, "float32", H5T_IEEE_F32LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(floats, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, whole_floats);
    const double fractions[3] = {0.5, 1.0, 2.0};
    const hid_t reals = H5Dcreate2(file, "fractions", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(reals, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, fractions);

    const hid_t text_type = H5Tcopy(H5T_C_S1);
    H5Tset_size(text_type, 16);
    H5Tset_strpad(text_type, H5T_STR_NULLPAD);
    const hid_t scalar = H5Screate(H5S_SCALAR);
    const char padded[16] = "fixed text";
    const hid_t text = H5Dcreate2(file, "fixed_text", text_type, scalar, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(text, text_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, padded);
    const hid_t attribute = H5Acreate2(file, "label", text_type, scalar, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(attribute, text_type, padded);
    for (const hid_t id : {integers, floats, reals, text}) {
      H5Dclose(id);
    }
    H5Aclose(attribute);
    H5Tclose(text_type);
    H5Sclose(scalar);
    H5Sclose(space);
    H5Fclose(file);
  }
  const Hdf5Input input(path);
  EXPECT_EQ(input.read_reals("int32"), (std::vector<double>{-1, 0, 7}));
  EXPECT_EQ(input.read_integers("int32"), (std::vector<std::int64_t>{-1, 0, 7}));
  EXPECT_EQ(input.read_integers("float32"), (std::vector<std::int64_t>{2, -3, 0}));
  EXPECT_EQ(input.read_reals("float32"), (std::vector<double>{2, -3, 0}));
  EXPECT_EQ(input.read_text("fixed_text"), "fixed text");
  EXPECT_EQ(input.attribute_text("/", "label"), "fixed text");
  // A real that is not a whole number is not silently truncated.
  EXPECT_THROW((void)input.read_integers("fractions"), std::runtime_error);
}

TEST_F(Hdf5OutputTest, InputErrorsNameTheFileAndTheObject) {
  const std::string missing = file("missing.h5");
  EXPECT_NE(runtime_error_of([&] { Hdf5Input input(missing); }).find(missing), std::string::npos);

  const std::string not_hdf5 = file("notes.h5");
  {
    std::ofstream notes(not_hdf5);
    notes << "not an HDF5 file\n";
  }
  EXPECT_NE(runtime_error_of([&] { Hdf5Input input(not_hdf5); }).find(not_hdf5), std::string::npos);

  const std::string path = file("run.h5");
  {
    Hdf5Output output(path, Hdf5Output::Mode::create_new);
    const std::vector<double> four = {1, 2, 3, 4};
    output.root().group("final").write("diameter", four, {4});
    output.root().write_text("scene", "seed: 1\n");
  }
  const Hdf5Input input(path);
  const auto names_both = [&](const std::string& message, const std::string& object) {
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find(object), std::string::npos) << message;
  };
  names_both(runtime_error_of([&] { (void)input.read_reals("/final/position"); }), "/final/position");
  names_both(runtime_error_of([&] { (void)input.read_vectors("/final/diameter"); }), "/final/diameter");
  names_both(runtime_error_of([&] { (void)input.read_text("/final/diameter"); }), "/final/diameter");
  names_both(runtime_error_of([&] { (void)input.read_reals("/scene"); }), "/scene");
  names_both(runtime_error_of([&] { (void)input.attribute_text("/", "status"); }), "status");
  names_both(runtime_error_of([&] { (void)input.attribute_real("/nowhere", "seed"); }), "/nowhere");
}

// A run killed with SIGKILL after a flush must leave a readable file holding everything
// written up to that flush.
TEST_F(Hdf5OutputTest, FileOfAKilledProcessKeepsEverythingFlushed) {
  const std::string path = file("killed.h5");
  constexpr int flushed = 300;
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // No gtest assertions in the child: it only writes and dies.
    Hdf5Output output(path, Hdf5Output::Mode::create_new);
    Sink& observer = output.root().group("observers").group("z");
    output.root().set_attribute("status", std::string_view("running"));
    for (int k = 0; k < flushed; ++k) {
      observer.append("strain", 0.01 * k);
    }
    output.flush();
    for (int k = flushed; k < flushed + 10; ++k) {
      observer.append("strain", 0.01 * k);  // never flushed
    }
    ::kill(::getpid(), SIGKILL);
    ::_exit(1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_EQ(WTERMSIG(status), SIGKILL);

  const Hdf5Input input(path);
  EXPECT_EQ(input.attribute_text("/", "status"), "running");
  const std::vector<double> strain = input.read_reals("/observers/z/strain");
  ASSERT_GE(strain.size(), static_cast<std::size_t>(flushed));
  for (int k = 0; k < flushed; ++k) {
    EXPECT_EQ(strain[static_cast<std::size_t>(k)], 0.01 * k);
  }
}

}  // namespace
}  // namespace thicket
