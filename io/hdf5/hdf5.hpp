#pragma once
/// THEO's HDF5 layer, one include: RAII handles (hdf5_handle.hpp), H5Error (hdf5_error.hpp),
/// files, groups and attributes (hdf5_file.hpp, hdf5_object.hpp), 1-D datasets
/// (hdf5_dataset.hpp) and extendible column tables for sweep results (hdf5_column_table.hpp).
#include "io/hdf5/hdf5_column_table.hpp"
#include "io/hdf5/hdf5_dataset.hpp"
#include "io/hdf5/hdf5_error.hpp"
#include "io/hdf5/hdf5_file.hpp"
#include "io/hdf5/hdf5_handle.hpp"
#include "io/hdf5/hdf5_object.hpp"
#include "io/hdf5/hdf5_types.hpp"
