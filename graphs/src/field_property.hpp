#pragma once
// Internal to graph_export.cpp: one named GraphML/DOT field read from (and written to) a bundle.
#include <charconv>
#include <functional>
#include <string>
#include <typeinfo>

#include <boost/lexical_cast.hpp>
#include <boost/property_map/dynamic_property_map.hpp>
#include <boost/throw_exception.hpp>

namespace thicket::graphs::detail {

// Boost's own dynamic_property_map_adaptor prints doubles with the stream's default 6 digits,
// which loses precision on a round trip; this one prints them with std::to_chars (shortest form
// that reads back exactly). Value must be one of GraphML's bool, int, long, double, std::string
// so that read_graphml hands it back as that very type.
template <class Key, class Value>
class FieldProperty final : public boost::dynamic_property_map {
 public:
  using Reader = std::function<Value(const Key&)>;
  using Writer = std::function<void(const Key&, const Value&)>;

  FieldProperty(Reader read, Writer write) : read_(std::move(read)), write_(std::move(write)) {}

  boost::any get(const boost::any& key) override { return read_(boost::any_cast<Key>(key)); }

  std::string get_string(const boost::any& key) override {
    const Value value = read_(boost::any_cast<Key>(key));
    if constexpr (std::is_same_v<Value, std::string>) {
      return value;
    } else {
      char text[64];
      const auto result = std::to_chars(text, text + sizeof text, value);
      return std::string(text, result.ptr);
    }
  }

  void put(const boost::any& key, const boost::any& value) override {
    if (!write_) BOOST_THROW_EXCEPTION(boost::dynamic_const_put_error());
    if (value.type() == typeid(Value)) {
      write_(boost::any_cast<Key>(key), boost::any_cast<Value>(value));
    } else {
      write_(boost::any_cast<Key>(key), boost::lexical_cast<Value>(boost::any_cast<std::string>(value)));
    }
  }

  [[nodiscard]] const std::type_info& key() const override { return typeid(Key); }
  [[nodiscard]] const std::type_info& value() const override { return typeid(Value); }

 private:
  Reader read_;
  Writer write_;
};

}  // namespace thicket::graphs::detail
