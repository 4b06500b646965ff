// FITS files for images, plane cubes and complex fields (through cfitsio).
//
// Everything is written as float64 (BITPIX = -64) so a round trip through a
// file is bit-exact. Axis order follows model/field.hpp: NAXIS1 = x (the
// fastest index of the buffer), NAXIS2 = y, NAXIS3 = plane; shapes in messages
// are given slowest first, as numpy prints them: (planes, y, x).
// A complex field is a cube of shape (2, N, N): plane 0 real, plane 1
// imaginary part.
//
// Writers go through AtomicFile, so a failed write leaves no file behind.
// Readers validate at the boundary: the shape found against the one expected,
// the file's size against the shape its header gives (before allocating) and
// every value finite; errors are std::invalid_argument naming the file.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "model/field.hpp"

namespace nlcwfs::io {

// A header keyword value: FITS floating, integer or string. Logical keywords
// read back as long 0 / 1.
using CardValue = std::variant<double, long, std::string>;

// One header card. Keys: upper-case letters, digits, '-' and '_'; keys longer
// than 8 characters are written with the HIERARCH convention. Strings and
// comments: printable ASCII; long strings use the CONTINUE convention.
struct Card {
  std::string key;
  CardValue value;
  std::string comment;
};

// User keywords of a file (structural keys such as BITPIX, NAXISn and COMMENT
// cards left out), by key.
using Header = std::map<std::string, CardValue>;

// Whether a reader insists on square planes (N x N).
enum class Shape { any, square };

// Write a 2-D float64 image. Throws std::invalid_argument for an empty image,
// a non-finite value or a bad card; std::runtime_error if the file cannot be
// written.
void write_image(const std::string& path, const Image& image, const std::vector<Card>& header = {});

// Write planes of one shape as a cube (P, Ny, Nx). Same errors as write_image,
// plus planes of unequal shape.
void write_cube(const std::string& path, const std::vector<Image>& planes,
                const std::vector<Card>& header = {});

// Write a complex field as a (2, Ny, Nx) cube: plane 0 real, plane 1 imaginary.
void write_field(const std::string& path, const Field& field, const std::vector<Card>& header = {});

// Read a 2-D image from the first HDU holding data. Throws
// std::invalid_argument if the file cannot be opened, is not 2-D, is not
// square when `shape` is Shape::square, or holds a NaN or Inf.
Image read_image(const std::string& path, Shape shape = Shape::any);

// Read a 3-D cube as planes. `planes` > 0 also requires that plane count.
std::vector<Image> read_cube(const std::string& path, Shape shape = Shape::any, long planes = 0);

// Read a (2, N, N) cube as a complex field.
Field read_field(const std::string& path);

// A cube written plane by plane, so that a run's screens need not all be in
// memory: shape and header first, then write() each plane in order, then
// commit(); destroyed without commit(), no file is left (as write_cube).
class CubeWriter {
 public:
  CubeWriter(const std::string& path, long nx, long ny, long planes, const std::vector<Card>& header = {});
  ~CubeWriter();
  CubeWriter(const CubeWriter&) = delete;
  CubeWriter& operator=(const CubeWriter&) = delete;
  void write(const Image& plane);  // the next plane; same errors as write_cube
  void commit();                   // after the last plane

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

// A cube read plane by plane; the shape (and the file's size against it) is
// checked on opening, as read_cube does.
class CubeReader {
 public:
  CubeReader(const std::string& path, Shape shape = Shape::any, long planes = 0);
  ~CubeReader();
  CubeReader(const CubeReader&) = delete;
  CubeReader& operator=(const CubeReader&) = delete;
  long planes() const { return axes_[2]; }
  long side() const { return axes_[0]; }  // NAXIS1 (x)
  Image read(long p) const;               // plane p, checked finite

 private:
  std::string path_;
  std::vector<long> axes_;
  void* file_ = nullptr;  // fitsfile*
};

// The data axes of the first HDU holding data, FITS order (NAXIS1 first),
// checked against the file's size; no pixel is read.
std::vector<long> data_shape(const std::string& path);

// The user keywords of the first HDU holding data.
Header read_header(const std::string& path);

// One keyword; integers convert to double. Throws std::invalid_argument if
// the key is missing (the message lists the keys present) or not numeric.
double read_key_double(const std::string& path, const std::string& key);
long read_key_long(const std::string& path, const std::string& key);
std::string read_key_string(const std::string& path, const std::string& key);

}  // namespace nlcwfs::io
