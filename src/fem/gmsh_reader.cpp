// Gmsh mesh input; see gmsh_reader.hpp. MSH 4.x (ASCII or binary) is read by PETSc's
// DMPlexCreateGmshFromFile; MSH 2.2 ASCII by the parser below (PETSc 3.18's region labels of a 2.2
// file were wrong: a roof's midspan curve group also held the diaphragm's edges).
// Element types used: 3 (4-node quadrangle), 2 (3-node triangle, a 3-vertex cell), 1 (line),
// 15 (point).
#include "fem/gmsh_reader.hpp"

#include "fem/shell_mesh.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace undex::fem {

namespace {

struct GmshFile {
  std::map<int, std::pair<int, std::string>> groups;  // physical tag -> (dimension, name)
  std::map<long, std::array<double, 3>> nodes;        // node tag -> coordinates
  struct Element {
    int type;
    int physical;
    std::vector<long> nodes;
  };
  std::vector<Element> elements;
};

// The most tags one MSH 2.2 element may carry (Gmsh writes 2: physical and elementary).
constexpr int kMaxElementTags = 64;

// Parses the file on the calling rank. Returns an empty string or the error message.
std::string ParseGmsh(const std::string& path, bool names_only, GmshFile* mesh) {
  std::ifstream in(path);
  if (!in) return "cannot open the file";
  std::string line;
  bool format_seen = false;
  while (std::getline(in, line)) {
    if (line.rfind("$MeshFormat", 0) == 0) {
      double version = 0.0;
      int file_type = -1;
      if (!(in >> version >> file_type)) return "malformed $MeshFormat section";
      if (version < 2.0 || version >= 3.0 || file_type != 0)
        return "only Gmsh MSH 4.x (ASCII or binary) and MSH 2.2 ASCII are read";
      format_seen = true;
    } else if (line.rfind("$PhysicalNames", 0) == 0) {
      int count;
      if (!(in >> count)) return "malformed $PhysicalNames section";
      for (int i = 0; i < count; ++i) {
        int dimension, tag;
        std::string name;
        if (!(in >> dimension >> tag)) return "malformed $PhysicalNames section";
        std::getline(in, name);
        const size_t first = name.find('"'), last = name.rfind('"');
        if (first == std::string::npos || last <= first) return "malformed $PhysicalNames entry";
        mesh->groups[tag] = {dimension, name.substr(first + 1, last - first - 1)};
      }
    } else if (line.rfind("$Nodes", 0) == 0 && !names_only) {
      long count;
      if (!(in >> count)) return "malformed $Nodes section";
      for (long i = 0; i < count; ++i) {
        long tag;
        std::array<double, 3> x;
        if (!(in >> tag >> x[0] >> x[1] >> x[2])) return "malformed $Nodes section";
        mesh->nodes[tag] = x;
      }
    } else if (line.rfind("$Elements", 0) == 0 && !names_only) {
      long count;
      if (!(in >> count)) return "malformed $Elements section";
      std::getline(in, line);
      for (long i = 0; i < count; ++i) {
        if (!std::getline(in, line)) return "malformed $Elements section";
        std::istringstream fields(line);
        long tag;
        int type, n_tags;
        if (!(fields >> tag >> type >> n_tags)) return "malformed $Elements entry";
        if (n_tags < 0 || n_tags > kMaxElementTags) return "malformed $Elements entry";
        std::vector<int> tags(n_tags);
        for (int& value : tags)
          if (!(fields >> value)) return "malformed $Elements entry";
        GmshFile::Element element{type, n_tags > 0 ? tags[0] : 0, {}};
        long node;
        while (fields >> node) element.nodes.push_back(node);
        const size_t expected = type == 3 ? 4 : type == 2 ? 3 : type == 1 ? 2 : type == 15 ? 1 : 0;
        if (expected && element.nodes.size() != expected) return "malformed $Elements entry";
        mesh->elements.push_back(element);
      }
    }
  }
  if (!format_seen) return "not a Gmsh mesh (no $MeshFormat section)";
  return "";
}

// The version and encoding of a mesh file's $MeshFormat line (the line is ASCII in every format).
std::string ReadMeshFormat(const std::string& path, double* version, bool* binary) {
  std::ifstream in(path);
  if (!in) return "cannot open the file";
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("$MeshFormat", 0) != 0) continue;
    int file_type = -1;
    if (!(in >> *version >> file_type)) return "malformed $MeshFormat section";
    *binary = file_type == 1;
    if (*version >= 4.0 && *version < 5.0) return "";
    if (*version >= 2.0 && *version < 3.0 && !*binary) return "";
    return "only Gmsh MSH 4.x (ASCII or binary) and MSH 2.2 ASCII are read";
  }
  return "not a Gmsh mesh (no $MeshFormat section)";
}

// The numbers of an MSH 4.1 section: whitespace-separated in an ASCII file; in a binary one in
// native byte order, counts and node/element tags as size_t, entity tags, dimensions and types as
// int, coordinates as double.
class Msh4Numbers {
 public:
  Msh4Numbers(std::istream& in, bool binary) : in_(in), binary_(binary) {}
  bool Size(std::uint64_t* value) {
    if (binary_) return Binary(value);
    long long number;
    if (!(in_ >> number) || number < 0) return false;
    *value = static_cast<std::uint64_t>(number);
    return true;
  }
  bool Int(long* value) {
    if (binary_) {
      std::int32_t number;
      if (!Binary(&number)) return false;
      *value = number;
      return true;
    }
    return static_cast<bool>(in_ >> *value);
  }
  bool Real(double* value) { return binary_ ? Binary(value) : static_cast<bool>(in_ >> *value); }

 private:
  template <class T>
  bool Binary(T* value) {
    return static_cast<bool>(in_.read(reinterpret_cast<char*>(value), sizeof(T)));
  }
  std::istream& in_;
  bool binary_;
};

// The longest Physical group name read from an MSH 4.x file (PETSc's reader copies names into
// fixed buffers; a name of a few hundred characters overran them).
constexpr size_t kMaxGroupName = 64;

// The most node tags a mesh may span (max - min + 1): readers size their arrays by it.
constexpr std::uint64_t kMaxTagSpan = 100000000;

// True for a $PhysicalNames entry as Gmsh writes it: a dimension 0..3, a blank, an integer tag,
// a blank, one quoted name of at most kMaxGroupName characters without '"' or '$', nothing after.
bool PhysicalNameEntry(std::string line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
  size_t at = 0;
  const auto blanks = [&] {
    const size_t start = at;
    while (at < line.size() && (line[at] == ' ' || line[at] == '\t')) ++at;
    return at > start;
  };
  const auto digits = [&] {
    const size_t start = at;
    while (at < line.size() && std::isdigit((unsigned char)line[at])) ++at;
    return at > start && at - start < 10;
  };
  blanks();
  if (at >= line.size() || line[at] < '0' || line[at] > '3') return false;
  ++at;
  if (!blanks()) return false;
  if (at < line.size() && line[at] == '-') ++at;
  if (!digits() || !blanks() || at >= line.size() || line[at] != '"') return false;
  const size_t close = line.find_first_of("\"$", at + 1);
  if (close == std::string::npos || line[close] != '"' || close - at - 1 > kMaxGroupName)
    return false;
  at = close + 1;
  blanks();
  return at == line.size();
}

// Checks an MSH 4.x file's structure before PETSc's reader sees it: the sections it reads, in
// order, each count within the file's size, every entity a node or element block names declared
// in $Entities, node and element tags within the header's range, every element's nodes present,
// element types points, lines, triangles and quadrilaterals. Returns an empty string or the error.
std::string CheckMsh4Structure(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot open the file";
  in.seekg(0, std::ios::end);
  const std::uint64_t file_size =
      static_cast<std::uint64_t>(std::max<std::streamoff>(in.tellg(), 0));
  in.seekg(0);
  bool binary = false, entities_seen = false, nodes_seen = false, elements_seen = false;
  std::array<std::set<long>, 4> entities;
  std::set<std::uint64_t> node_tags;
  std::string line;
  const auto end_of_section = [&](const std::string& name) {
    in >> std::ws;
    if (!std::getline(in, line)) return false;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return line == "$End" + name;
  };
  bool format_seen = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] != '$') return "malformed file (text outside a section)";
    const std::string name = line.substr(1);
    const std::string malformed = "malformed $" + name + " section";
    if (!format_seen && name != "MeshFormat") return "not a Gmsh mesh ($MeshFormat is not first)";
    Msh4Numbers numbers(in, binary);
    if (name == "MeshFormat") {
      double version = 0.0;
      int file_type = -1, data_size = 0;
      if (format_seen || !(in >> version >> file_type >> data_size)) return malformed;
      if (version < 4.0 || version >= 5.0 || (file_type != 0 && file_type != 1)) return malformed;
      binary = file_type == 1;
      if (binary) {
        std::int32_t one = 0;
        std::getline(in, line);
        if (data_size != sizeof(std::uint64_t) || !in.read(reinterpret_cast<char*>(&one), 4) ||
            one != 1)
          return "a binary MSH 4.x file must be written with 8-byte sizes in this machine's byte "
                 "order";
      }
      format_seen = true;
    } else if (name == "PhysicalNames") {
      long count;
      if (!(in >> count) || count < 0 || (std::uint64_t)count > file_size) return malformed;
      std::getline(in, line);  // the rest of the count's line
      for (long i = 0; i < count; ++i) {
        // "dim tag "name"", as Gmsh writes it, and nothing else (PETSc's reader trusts it).
        if (!std::getline(in, line) || !PhysicalNameEntry(line))
          return "malformed $PhysicalNames entry";
      }
    } else if (name == "Entities") {
      std::array<std::uint64_t, 4> counts;
      if (entities_seen || nodes_seen) return malformed;
      for (std::uint64_t& count : counts)
        if (!numbers.Size(&count) || count > file_size) return malformed;
      for (int dimension = 0; dimension < 4; ++dimension) {
        for (std::uint64_t i = 0; i < counts[dimension]; ++i) {
          long tag, value;
          double x;
          std::uint64_t n_physical, n_bounding = 0;
          if (!numbers.Int(&tag)) return malformed;
          for (int k = 0; k < (dimension == 0 ? 3 : 6); ++k)
            if (!numbers.Real(&x)) return malformed;
          if (!numbers.Size(&n_physical) || n_physical > file_size) return malformed;
          for (std::uint64_t k = 0; k < n_physical; ++k)
            if (!numbers.Int(&value)) return malformed;
          if (dimension > 0 && (!numbers.Size(&n_bounding) || n_bounding > file_size))
            return malformed;
          for (std::uint64_t k = 0; k < n_bounding; ++k)
            if (!numbers.Int(&value) || !entities[dimension - 1].count(std::labs(value)))
              return malformed;
          if (!entities[dimension].insert(tag).second) return malformed;
        }
      }
      entities_seen = true;
    } else if (name == "Nodes" || name == "Elements") {
      const bool nodes = name == "Nodes";
      if (!entities_seen || (nodes ? nodes_seen : (elements_seen || !nodes_seen)))
        return "malformed file ($Entities, $Nodes and $Elements once each, in this order)";
      std::uint64_t n_blocks, n_items, min_tag, max_tag, counted = 0;
      if (!numbers.Size(&n_blocks) || !numbers.Size(&n_items) || !numbers.Size(&min_tag) ||
          !numbers.Size(&max_tag) || n_blocks > file_size || n_items > file_size)
        return malformed;
      if (n_items > 0 && (min_tag > max_tag || max_tag - min_tag >= kMaxTagSpan))
        return malformed + " (tag range)";
      std::set<std::uint64_t> element_tags;
      for (std::uint64_t block = 0; block < n_blocks; ++block) {
        long dimension, entity, kind;
        std::uint64_t n_in_block;
        if (!numbers.Int(&dimension) || !numbers.Int(&entity) || !numbers.Int(&kind) ||
            !numbers.Size(&n_in_block) || n_in_block > file_size - counted)
          return malformed;
        if (dimension < 0 || dimension > 3 || !entities[dimension].count(entity))
          return malformed + " (a block of an undeclared entity)";
        counted += n_in_block;
        if (nodes) {
          if (kind != 0) return "parametric nodes are not read";
          std::vector<std::uint64_t> tags(n_in_block);
          for (std::uint64_t& tag : tags)
            if (!numbers.Size(&tag) || tag < min_tag || tag > max_tag ||
                !node_tags.insert(tag).second)
              return malformed + " (node tag)";
          double x;
          for (std::uint64_t k = 0; k < 3 * n_in_block; ++k)
            if (!numbers.Real(&x)) return malformed;
        } else {
          const int n_nodes = kind == 15 ? 1 : kind == 1 ? 2 : kind == 2 ? 3 : kind == 3 ? 4 : 0;
          if (!n_nodes)
            return "element type " + std::to_string(kind) +
                   " is not read (points, lines, triangles and quadrilaterals)";
          const long element_dimension = kind == 15 ? 0 : kind == 1 ? 1 : 2;
          if (dimension != element_dimension)
            return malformed + " (element type and entity dimension differ)";
          for (std::uint64_t e = 0; e < n_in_block; ++e) {
            std::uint64_t tag;
            if (!numbers.Size(&tag) || tag < min_tag || tag > max_tag ||
                !element_tags.insert(tag).second)
              return malformed + " (element tag)";
            for (int k = 0; k < n_nodes; ++k)
              if (!numbers.Size(&tag) || !node_tags.count(tag))
                return "an element refers to a missing node";
          }
        }
      }
      if (counted != n_items) return malformed + " (counts)";
      (nodes ? nodes_seen : elements_seen) = true;
    } else {
      return "section $" + name +
             " is not read (only $MeshFormat, $PhysicalNames, $Entities, $Nodes, $Elements)";
    }
    if (!end_of_section(name)) return malformed;
  }
  if (!format_seen) return "not a Gmsh mesh (no $MeshFormat section)";
  if (!elements_seen) return "no $Elements section";
  return "";
}

// MSH 4.x through PETSc (on this rank alone): the surface Physical groups become parts (the
// region labels holding cells), every other group a vertex set (the vertices of its labelled
// edges and points). Fills the names, and unless names_only the cells (cone order: the closure's
// vertices), their parts, the used vertices' coordinates and each set's vertices. Returns an empty
// string or the error message.
std::string ReadWithPetsc(const std::string& path, bool names_only,
                          std::vector<std::string>* part_names, std::vector<std::string>* set_names,
                          std::vector<PetscInt>* cell_offsets, std::vector<PetscInt>* cell_vertices,
                          std::vector<PetscInt>* cell_parts, std::vector<PetscReal>* coordinates,
                          std::vector<std::vector<PetscInt>>* set_vertices) {
  // Region names as labels, vertices of Physical Points labelled, 3D coordinates of a surface
  // mesh (else z is dropped); a private options database, so that the user's stays untouched.
  // PETSc's reader trusts the file's counts and references; a malformed file can crash it.
  const std::string structure_error = CheckMsh4Structure(path);
  if (!structure_error.empty()) return structure_error;
  PetscOptions options;
  DM dm = nullptr;
  if (PetscOptionsCreate(&options)) return "cannot create an options database";
  PetscOptionsSetValue(options, "-dm_plex_gmsh_use_regions", nullptr);
  PetscOptionsSetValue(options, "-dm_plex_gmsh_mark_vertices", nullptr);
  PetscOptionsSetValue(options, "-dm_plex_gmsh_spacedim", "3");
  PetscOptionsPush(options);
  PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
  const PetscErrorCode read_error =
      DMPlexCreateGmshFromFile(PETSC_COMM_SELF, path.c_str(), PETSC_TRUE, &dm);
  PetscPopErrorHandler();
  PetscOptionsPop();
  PetscOptionsDestroy(&options);
  if (read_error)
    return "PETSc's Gmsh reader failed (PETSc error " + std::to_string(read_error) + ")";
  std::string error;
  PetscInt dimension = 0, cell_start = 0, cell_end = 0, vertex_start = 0, vertex_end = 0;
  PetscInt n_labels = 0;
  DMGetDimension(dm, &dimension);
  DMPlexGetHeightStratum(dm, 0, &cell_start, &cell_end);
  DMPlexGetDepthStratum(dm, 0, &vertex_start, &vertex_end);
  DMGetNumLabels(dm, &n_labels);
  if (dimension != 2)
    error = "not a surface mesh (its elements are " + std::to_string(dimension) + "-dimensional)";
  // Classify the region labels and gather their points.
  std::vector<std::vector<PetscInt>> part_cells, set_points;
  for (PetscInt l = 0; l < n_labels && error.empty(); ++l) {
    const char* name;
    DMLabel label;
    IS values;
    DMGetLabelName(dm, l, &name);
    const std::string label_name = name;
    if (label_name == "depth" || label_name == "celltype") continue;
    DMGetLabel(dm, name, &label);
    DMLabelGetValueIS(label, &values);
    PetscInt n_values;
    const PetscInt* value_array;
    ISGetLocalSize(values, &n_values);
    ISGetIndices(values, &value_array);
    std::vector<PetscInt> points;
    for (PetscInt v = 0; v < n_values; ++v) {
      IS stratum;
      PetscInt n_points;
      const PetscInt* point_array;
      DMLabelGetStratumIS(label, value_array[v], &stratum);
      if (!stratum) continue;
      ISGetLocalSize(stratum, &n_points);
      ISGetIndices(stratum, &point_array);
      points.insert(points.end(), point_array, point_array + n_points);
      ISRestoreIndices(stratum, &point_array);
      ISDestroy(&stratum);
    }
    ISRestoreIndices(values, &value_array);
    ISDestroy(&values);
    const bool has_cells = std::any_of(points.begin(), points.end(), [&](PetscInt point) {
      return point >= cell_start && point < cell_end;
    });
    (has_cells ? part_names : set_names)->push_back(label_name);
    (has_cells ? part_cells : set_points).push_back(points);
  }
  if (error.empty() && part_names->empty())
    error = "no surface Physical group (each shell part must be one)";
  if (!error.empty() || names_only) {
    DMDestroy(&dm);
    return error;
  }
  // Cells: their vertices in closure order (the cone order of the uninterpolated mesh).
  std::vector<PetscInt> compact(vertex_end - vertex_start, -1);
  PetscSection coordinate_section;
  Vec coordinate_vector;
  const PetscScalar* coordinate_array;
  DMGetCoordinateSection(dm, &coordinate_section);
  DMGetCoordinatesLocal(dm, &coordinate_vector);
  VecGetArrayRead(coordinate_vector, &coordinate_array);
  auto compact_vertex = [&](PetscInt vertex) {
    PetscInt& index = compact[vertex - vertex_start];
    if (index < 0) {
      index = static_cast<PetscInt>(coordinates->size() / 3);
      PetscInt offset;
      PetscSectionGetOffset(coordinate_section, vertex, &offset);
      for (int d = 0; d < 3; ++d) coordinates->push_back(coordinate_array[offset + d]);
    }
    return index;
  };
  cell_parts->assign(cell_end - cell_start, -1);
  for (size_t part = 0; part < part_cells.size(); ++part)
    for (PetscInt point : part_cells[part])
      if (point >= cell_start && point < cell_end)
        (*cell_parts)[point - cell_start] = static_cast<PetscInt>(part);
  for (PetscInt cell = cell_start; cell < cell_end && error.empty(); ++cell) {
    if ((*cell_parts)[cell - cell_start] < 0) {
      error = "a surface element belongs to no surface Physical group";
      break;
    }
    PetscInt* closure = nullptr;
    PetscInt closure_size;
    DMPlexGetTransitiveClosure(dm, cell, PETSC_TRUE, &closure_size, &closure);
    PetscInt corners = 0;
    for (PetscInt i = 0; i < closure_size; ++i) {
      const PetscInt point = closure[2 * i];
      if (point < vertex_start || point >= vertex_end) continue;
      cell_vertices->push_back(compact_vertex(point));
      ++corners;
    }
    DMPlexRestoreTransitiveClosure(dm, cell, PETSC_TRUE, &closure_size, &closure);
    if (corners != 3 && corners != 4) error = "only triangles and quadrilaterals are supported";
    cell_offsets->push_back(static_cast<PetscInt>(cell_vertices->size()));
  }
  // Sets: the vertices of their points' closures (edges of curves, vertices of points).
  set_vertices->assign(set_points.size(), {});
  for (size_t set = 0; set < set_points.size() && error.empty(); ++set) {
    for (PetscInt point : set_points[set]) {
      PetscInt* closure = nullptr;
      PetscInt closure_size;
      DMPlexGetTransitiveClosure(dm, point, PETSC_TRUE, &closure_size, &closure);
      for (PetscInt i = 0; i < closure_size; ++i) {
        const PetscInt vertex = closure[2 * i];
        if (vertex >= vertex_start && vertex < vertex_end && compact[vertex - vertex_start] >= 0)
          (*set_vertices)[set].push_back(compact[vertex - vertex_start]);
      }
      DMPlexRestoreTransitiveClosure(dm, point, PETSC_TRUE, &closure_size, &closure);
    }
  }
  VecRestoreArrayRead(coordinate_vector, &coordinate_array);
  DMDestroy(&dm);
  return error;
}

PetscErrorCode BroadcastString(MPI_Comm comm, std::string* text) {
  PetscFunctionBeginUser;
  long size = static_cast<long>(text->size());
  PetscCallMPI(MPI_Bcast(&size, 1, MPI_LONG, 0, comm));
  text->resize(size);
  PetscCallMPI(MPI_Bcast(text->data(), static_cast<int>(size), MPI_CHAR, 0, comm));
  PetscFunctionReturn(0);
}

std::vector<std::string> SplitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream stream(text);
  std::string line;
  while (std::getline(stream, line))
    if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace

PetscErrorCode ScanGmshGroups(MPI_Comm comm, const std::string& file,
                              std::vector<std::string>* part_names,
                              std::vector<std::string>* set_names) {
  PetscMPIInt rank;
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  std::string error, parts, sets;
  if (rank == 0) {
    double version = 0.0;
    bool binary = false;
    error = ReadMeshFormat(file, &version, &binary);
    if (error.empty() && version >= 4.0) {
      std::vector<std::string> part_list, set_list;
      error = ReadWithPetsc(file, true, &part_list, &set_list, nullptr, nullptr, nullptr, nullptr,
                            nullptr);
      for (const std::string& name : part_list) parts += name + "\n";
      for (const std::string& name : set_list) sets += name + "\n";
    } else if (error.empty()) {
      GmshFile mesh;
      error = ParseGmsh(file, true, &mesh);
      for (const auto& [tag, group] : mesh.groups)
        (group.first == 2 ? parts : sets) += group.second + "\n";
    }
  }
  PetscCall(BroadcastString(comm, &error));
  PetscCheck(error.empty(), comm, PETSC_ERR_FILE_UNEXPECTED, "-shell_mesh %s: %s", file.c_str(),
             error.c_str());
  PetscCall(BroadcastString(comm, &parts));
  PetscCall(BroadcastString(comm, &sets));
  *part_names = SplitLines(parts);
  *set_names = SplitLines(sets);
  PetscCheck(!part_names->empty(), comm, PETSC_ERR_USER_INPUT,
             "-shell_mesh %s: no surface Physical group (each shell part must be one)",
             file.c_str());
  PetscFunctionReturn(0);
}

PetscErrorCode CreateGmshMesh(MPI_Comm comm, const std::string& file,
                              const std::vector<std::string>& part_names,
                              const std::vector<std::string>& set_names, DM* dm) {
  PetscMPIInt rank;
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  GmshFile mesh;
  std::string error;
  std::vector<PetscInt> cell_offsets(1, 0), cell_vertices, cell_parts;
  std::vector<PetscReal> coordinates;
  std::map<long, PetscInt> vertex_of_node;
  std::vector<std::vector<PetscInt>> set_vertices(set_names.size());
  double version = 0.0;
  bool binary = false;
  if (rank == 0) error = ReadMeshFormat(file, &version, &binary);
  if (rank == 0 && error.empty() && version >= 4.0) {
    // Parts and sets come in the reader's order; map them onto the callers' by name.
    std::vector<std::string> file_parts, file_sets;
    std::vector<std::vector<PetscInt>> file_set_vertices;
    error = ReadWithPetsc(file, false, &file_parts, &file_sets, &cell_offsets, &cell_vertices,
                          &cell_parts, &coordinates, &file_set_vertices);
    for (PetscInt& part : cell_parts) {
      if (!error.empty()) break;
      const auto found = std::find(part_names.begin(), part_names.end(), file_parts[part]);
      part = found == part_names.end() ? 0 : static_cast<PetscInt>(found - part_names.begin());
    }
    for (size_t s = 0; s < file_sets.size(); ++s) {
      const auto found = std::find(set_names.begin(), set_names.end(), file_sets[s]);
      if (found != set_names.end()) set_vertices[found - set_names.begin()] = file_set_vertices[s];
    }
  } else if (rank == 0 && error.empty()) {
    error = ParseGmsh(file, false, &mesh);
    std::map<int, int> part_of_tag, set_of_tag;
    for (const auto& [tag, group] : mesh.groups) {
      const std::vector<std::string>& names = group.first == 2 ? part_names : set_names;
      for (size_t i = 0; i < names.size(); ++i)
        if (names[i] == group.second) (group.first == 2 ? part_of_tag : set_of_tag)[tag] = (int)i;
    }
    for (const GmshFile::Element& element : mesh.elements) {
      if (!error.empty()) break;
      if (element.type != 3 && element.type != 2) continue;
      const auto part = part_of_tag.find(element.physical);
      if (part == part_of_tag.end()) {
        error = "a surface element belongs to no surface Physical group";
        break;
      }
      for (long node : element.nodes) {
        if (!mesh.nodes.count(node)) {
          error = "an element refers to a missing node";
          break;
        }
        if (!vertex_of_node.count(node)) {
          const PetscInt vertex = static_cast<PetscInt>(vertex_of_node.size());
          vertex_of_node[node] = vertex;
          for (double x : mesh.nodes[node]) coordinates.push_back(x);
        }
        cell_vertices.push_back(vertex_of_node[node]);
      }
      cell_offsets.push_back(static_cast<PetscInt>(cell_vertices.size()));
      cell_parts.push_back(part->second);
    }
    if (error.empty() && cell_parts.empty()) error = "no quadrilateral or triangle elements";
    for (const GmshFile::Element& element : mesh.elements) {
      const auto set = set_of_tag.find(element.physical);
      if (element.type == 3 || element.type == 2 || set == set_of_tag.end()) continue;
      for (long node : element.nodes) {
        const auto vertex = vertex_of_node.find(node);
        if (vertex != vertex_of_node.end()) set_vertices[set->second].push_back(vertex->second);
      }
    }
  }
  PetscCall(BroadcastString(comm, &error));
  PetscCheck(error.empty(), comm, PETSC_ERR_FILE_UNEXPECTED, "-shell_mesh %s: %s", file.c_str(),
             error.c_str());
  const PetscInt n_cells = static_cast<PetscInt>(cell_parts.size());
  PetscCall(CreateShellPlex(comm, cell_offsets, cell_vertices, coordinates, dm));
  PetscCall(DMCreateLabel(*dm, "part"));
  for (const std::string& name : set_names) PetscCall(DMCreateLabel(*dm, name.c_str()));
  if (rank == 0) {
    DMLabel part_label;
    PetscCall(DMGetLabel(*dm, "part", &part_label));
    for (PetscInt cell = 0; cell < n_cells; ++cell)
      PetscCall(DMLabelSetValue(part_label, cell, cell_parts[cell]));
    for (size_t s = 0; s < set_names.size(); ++s) {
      DMLabel label;
      PetscCall(DMGetLabel(*dm, set_names[s].c_str(), &label));
      for (PetscInt vertex : set_vertices[s])
        PetscCall(DMLabelSetValue(label, n_cells + vertex, 1));
    }
  }
  PetscCall(DistributeShellMesh(dm));
  PetscFunctionReturn(0);
}

}  // namespace undex::fem
