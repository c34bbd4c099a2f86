#pragma once
// The structured HDF5 inputs of fuzz_readers: a text that lists a file's objects, which the
// target writes with libhdf5 into a well-formed file before thicket's readers read it. So the
// fuzzer varies what a file holds (objects missing, shapes, types, lengths, values), the
// damage a hand-made or foreign file has, without libhdf5's own parser of damaged bytes in
// the way. One object per line:
//   d PATH TYPE SHAPE VALUES...   numeric dataset: TYPE i (int64) or f (float64); SHAPE - (scalar),
//                                 N or NxM...; VALUES repeat to fill the shape (none: zeros)
//   a PATH NAME TYPE VALUE        numeric scalar attribute of the group or dataset PATH
//   t PATH TEXT...                text dataset (variable-length UTF-8, as thicket writes /scene)
//   s PATH NAME TEXT...           text attribute
// Groups on the way are made; a line that does not parse, or that libhdf5 refuses, is skipped.
#include <hdf5.h>

#include <algorithm>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace thicket::fuzz {

inline constexpr std::size_t max_spec_elements = 4096;

class Hdf5Spec {
 public:
  // Writes the file that `spec` lists to `path` (replaced); false if libhdf5 cannot create it.
  static bool write(const std::string& spec, const std::string& path) {
    (void)H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file < 0) return false;
    const hid_t links = H5Pcreate(H5P_LINK_CREATE);
    (void)H5Pset_create_intermediate_group(links, 1);
    std::istringstream lines(spec);
    std::string line;
    while (std::getline(lines, line)) write_line(file, links, line);
    (void)H5Pclose(links);
    (void)H5Fclose(file);
    return true;
  }

 private:
  static std::vector<hsize_t> parse_shape(const std::string& text, bool& ok) {
    std::vector<hsize_t> dims;
    ok = true;
    if (text == "-") return dims;
    std::istringstream parts(text);
    std::string part;
    std::size_t count = 1;
    while (std::getline(parts, part, 'x')) {
      try {
        const unsigned long extent = std::stoul(part);
        if (extent > max_spec_elements) ok = false;
        dims.push_back(extent);
        count *= std::max<std::size_t>(extent, 1);
      } catch (const std::exception&) {
        ok = false;
      }
      if (!ok || count > max_spec_elements || dims.size() > 4) {
        ok = false;
        return dims;
      }
    }
    ok = !dims.empty();
    return dims;
  }

  static std::string rest_of(std::istringstream& in) {
    std::string rest;
    std::getline(in, rest);
    if (!rest.empty() && rest[0] == ' ') rest.erase(0, 1);
    return rest;
  }

  // The object PATH names, or the root for "/"; the caller closes it.
  static hid_t open_object(hid_t file, hid_t links, const std::string& path) {
    if (path == "/") return H5Oopen(file, "/", H5P_DEFAULT);
    const hid_t existing = H5Oopen(file, path.c_str(), H5P_DEFAULT);
    if (existing >= 0) return existing;
    const hid_t group = H5Gcreate2(file, path.c_str(), links, H5P_DEFAULT, H5P_DEFAULT);
    return group;
  }

  static void write_text_attribute(hid_t object, const std::string& name, const std::string& text) {
    const hid_t type = H5Tcopy(H5T_C_S1);
    (void)H5Tset_size(type, H5T_VARIABLE);
    (void)H5Tset_cset(type, H5T_CSET_UTF8);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attribute = H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
    const char* pointer = text.c_str();
    if (attribute >= 0) {
      (void)H5Awrite(attribute, type, &pointer);
      (void)H5Aclose(attribute);
    }
    (void)H5Sclose(space);
    (void)H5Tclose(type);
  }

  static void write_line(hid_t file, hid_t links, const std::string& line) {
    std::istringstream in(line);
    std::string kind;
    std::string path;
    if (!(in >> kind >> path) || path.empty() || path[0] != '/') return;
    if (kind == "d") {
      std::string type_name;
      std::string shape_text;
      if (!(in >> type_name >> shape_text) || (type_name != "i" && type_name != "f")) return;
      bool ok = false;
      const std::vector<hsize_t> dims = parse_shape(shape_text, ok);
      if (!ok) return;
      std::size_t count = 1;
      for (const hsize_t extent : dims) count *= extent;
      std::vector<double> given;
      double value = 0.0;
      while (in >> value) given.push_back(value);
      std::vector<double> reals(count);
      for (std::size_t k = 0; k < count; ++k) reals[k] = given.empty() ? 0.0 : given[k % given.size()];
      const hid_t space = dims.empty() ? H5Screate(H5S_SCALAR)
                                       : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
      const bool integer = type_name == "i";
      const hid_t dataset = H5Dcreate2(file, path.c_str(), integer ? H5T_STD_I64LE : H5T_IEEE_F64LE, space, links,
                                       H5P_DEFAULT, H5P_DEFAULT);
      if (dataset >= 0 && count > 0) {
        if (integer) {
          std::vector<std::int64_t> integers(count);
          for (std::size_t k = 0; k < count; ++k) {
            const double r = reals[k];
            integers[k] = r >= -9.2e18 && r <= 9.2e18 ? static_cast<std::int64_t>(r) : 0;
          }
          (void)H5Dwrite(dataset, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, integers.data());
        } else {
          (void)H5Dwrite(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, reals.data());
        }
      }
      if (dataset >= 0) (void)H5Dclose(dataset);
      (void)H5Sclose(space);
    } else if (kind == "a" || kind == "s") {
      std::string name;
      if (!(in >> name)) return;
      const hid_t object = open_object(file, links, path);
      if (object < 0) return;
      if (kind == "s") {
        write_text_attribute(object, name, rest_of(in));
      } else {
        std::string type_name;
        double value = 0.0;
        if (in >> type_name >> value && (type_name == "i" || type_name == "f")) {
          const hid_t space = H5Screate(H5S_SCALAR);
          const bool integer = type_name == "i";
          const hid_t attribute = H5Acreate2(object, name.c_str(), integer ? H5T_STD_I64LE : H5T_IEEE_F64LE, space,
                                             H5P_DEFAULT, H5P_DEFAULT);
          if (attribute >= 0) {
            const std::int64_t whole = value >= -9.2e18 && value <= 9.2e18 ? static_cast<std::int64_t>(value) : 0;
            if (integer) {
              (void)H5Awrite(attribute, H5T_NATIVE_INT64, &whole);
            } else {
              (void)H5Awrite(attribute, H5T_NATIVE_DOUBLE, &value);
            }
            (void)H5Aclose(attribute);
          }
          (void)H5Sclose(space);
        }
      }
      (void)H5Oclose(object);
    } else if (kind == "t") {
      const std::string text = rest_of(in);
      const hid_t type = H5Tcopy(H5T_C_S1);
      (void)H5Tset_size(type, H5T_VARIABLE);
      (void)H5Tset_cset(type, H5T_CSET_UTF8);
      const hid_t space = H5Screate(H5S_SCALAR);
      const hid_t dataset = H5Dcreate2(file, path.c_str(), type, space, links, H5P_DEFAULT, H5P_DEFAULT);
      const char* pointer = text.c_str();
      if (dataset >= 0) {
        (void)H5Dwrite(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &pointer);
        (void)H5Dclose(dataset);
      }
      (void)H5Sclose(space);
      (void)H5Tclose(type);
    }
  }
};

}  // namespace thicket::fuzz
