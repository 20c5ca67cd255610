#include "io/hdf5/hdf5_column_table.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "io/hdf5/hdf5_error.hpp"

namespace theo::hdf5 {

namespace {

/// Names of the links directly in `group`, in name order.
std::vector<std::string> link_names(const Group& group) {
  H5G_info_t info;
  if (H5Gget_info(group.id(), &info) < 0) group.fail("list columns");
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t length = H5Lget_name_by_idx(group.id(), ".", H5_INDEX_NAME, H5_ITER_INC, i,
                                              nullptr, 0, H5P_DEFAULT);
    if (length < 0) group.fail("list columns");
    std::string name(static_cast<std::size_t>(length) + 1, '\0');
    if (H5Lget_name_by_idx(group.id(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(),
                           name.size(), H5P_DEFAULT) < 0)
      group.fail("list columns");
    name.resize(static_cast<std::size_t>(length));
    names.push_back(std::move(name));
  }
  return names;
}

/// The ElementType a ColumnData alternative holds.
ElementType type_of(const ColumnData& data) {
  return std::visit(
      [](auto span) { return Element<typename decltype(span)::value_type>::type; }, data);
}

std::size_t size_of(const ColumnData& data) {
  return std::visit([](auto span) { return span.size(); }, data);
}

}  // namespace

ColumnTable ColumnTable::create(const Location& parent, const std::string& name,
                                std::span<const ColumnSpec> columns, const Chunking& chunking) {
  Group group = Group::create(parent, name);
  std::vector<Dataset> datasets;
  datasets.reserve(columns.size());
  for (const ColumnSpec& c : columns)
    datasets.push_back(
        Dataset::create_extendible(group, c.name, c.type, chunking, {c.units, c.description}));
  return ColumnTable(std::move(group), {columns.begin(), columns.end()}, std::move(datasets));
}

ColumnTable ColumnTable::open(const Location& parent, const std::string& name,
                              std::span<const ColumnSpec> columns) {
  Group group = Group::open(parent, name);
  const auto mismatch = [&](const std::string& why) {
    throw H5Error(group.file_path(), group.name(), "open column table", why);
  };
  std::vector<std::string> stored = link_names(group);
  std::vector<Dataset> datasets;
  datasets.reserve(columns.size());
  for (const ColumnSpec& c : columns) {
    const auto found = std::find(stored.begin(), stored.end(), c.name);
    if (found == stored.end()) mismatch("column '" + c.name + "' is missing");
    stored.erase(found);
    Dataset d = Dataset::open(group, c.name);
    if (d.element_type() != c.type)
      mismatch("column '" + c.name + "' holds " + std::string(to_string(d.element_type())) +
               ", expected " + std::string(to_string(c.type)));
    const std::string units = d.attribute<std::string>("units");
    if (units != c.units)
      mismatch("column '" + c.name + "' is in '" + units + "', expected '" + c.units + "'");
    datasets.push_back(std::move(d));
  }
  if (!stored.empty()) mismatch("unexpected column '" + stored.front() + "'");
  return ColumnTable(std::move(group), {columns.begin(), columns.end()}, std::move(datasets));
}

const Dataset& ColumnTable::column(std::string_view column_name) const {
  for (std::size_t i = 0; i < specs_.size(); ++i)
    if (specs_[i].name == column_name) return datasets_[i];
  throw std::out_of_range(group_.name() + ": no column '" + std::string(column_name) + "'");
}

hsize_t ColumnTable::rows() const {
  if (datasets_.empty()) return 0;
  hsize_t shortest = std::numeric_limits<hsize_t>::max();
  for (const Dataset& d : datasets_) shortest = std::min(shortest, d.size());
  return shortest;
}

void ColumnTable::append(std::span<const ColumnData> block) {
  const auto bad = [&](const std::string& why) {
    throw std::invalid_argument(group_.name() + ": append: " + why);
  };
  if (block.size() != specs_.size())
    bad(std::to_string(block.size()) + " columns given, table has " +
        std::to_string(specs_.size()));
  for (std::size_t i = 0; i < block.size(); ++i) {
    if (type_of(block[i]) != specs_[i].type)
      bad("column '" + specs_[i].name + "' is " + std::string(to_string(specs_[i].type)) +
          ", given " + std::string(to_string(type_of(block[i]))));
    if (size_of(block[i]) != size_of(block.front()))
      bad("column '" + specs_[i].name + "' has " + std::to_string(size_of(block[i])) +
          " values, column '" + specs_.front().name + "' " + std::to_string(size_of(block.front())));
  }
  for (std::size_t i = 0; i < block.size(); ++i)
    std::visit([&](auto span) { datasets_[i].append(span); }, block[i]);
}

void ColumnTable::truncate(hsize_t rows) {
  for (Dataset& d : datasets_) d.truncate(rows);
}

void ColumnTable::flush() const {
  for (const Dataset& d : datasets_) d.flush();
}

void ColumnTable::refresh() {
  for (Dataset& d : datasets_) d.refresh();
}

}  // namespace theo::hdf5
