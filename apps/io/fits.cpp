// FITS reading and writing (see fits.hpp for the layout and the errors).
//
// Files are opened with cfitsio's *diskfile* calls, which take the name
// literally: the extended-filename syntax of fits_open_file ("f.fits[1]",
// "!f.fits", "f.fits(template)") would misread paths holding brackets or
// parentheses. AtomicFile has already removed any stale temporary, so the
// '!' clobber prefix is not needed.
#include "apps/io/fits.hpp"

#include <fitsio.h>

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <memory>
#include <set>
#include <stdexcept>

#include "apps/io/atomic_file.hpp"

namespace nlcwfs::io {
namespace {

struct FitsCloser {
  void operator()(fitsfile* f) const {
    int status = 0;
    fits_close_file(f, &status);
  }
};
using FitsPtr = std::unique_ptr<fitsfile, FitsCloser>;

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// cfitsio keeps a message stack besides the status; the status text is the
// useful part, and the stack is cleared so it does not grow across calls.
std::string cfitsio_text(int status) {
  char text[FLEN_STATUS] = {};
  fits_get_errstatus(status, text);
  fits_clear_errmsg();
  return "cfitsio status " + std::to_string(status) + " (" + text + ")";
}

[[noreturn]] void fail_write(const std::string& path, const std::string& what, int status) {
  throw std::runtime_error("cannot write " + quoted(path) + ": " + what + ": " + cfitsio_text(status));
}

[[noreturn]] void fail_read(const std::string& path, const std::string& what, int status) {
  throw std::invalid_argument("cannot read " + quoted(path) + ": " + what + ": " + cfitsio_text(status));
}

// Shape as numpy prints it: slowest axis first. `axes` is in FITS order.
std::string shape_text(const std::vector<long>& axes) {
  std::string s = "(";
  for (size_t i = axes.size(); i-- > 0;) {
    s += std::to_string(axes[i]);
    if (i > 0) s += ", ";
  }
  if (axes.size() == 1) s += ",";
  return s + ")";
}

std::string number_text(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

std::string value_text(double v) { return std::isnan(v) ? "NaN" : (v > 0 ? "+Inf" : "-Inf"); }

// Index of the first NaN or Inf in p[0, n), or -1.
long first_nonfinite(const double* p, long n) {
  for (long i = 0; i < n; ++i)
    if (!std::isfinite(p[i])) return i;
  return -1;
}

// "(plane 1, y 3, x 5)" or "(y 3, x 5)" for the element at `i` of a plane.
std::string where(long plane, long i, long nx) {
  std::string s = "(";
  if (plane >= 0) s += "plane " + std::to_string(plane) + ", ";
  return s + "y " + std::to_string(i / nx) + ", x " + std::to_string(i % nx) + ")";
}

// Keys the writer owns (the data layout) or that are not key = value cards.
bool is_structural(const std::string& key) {
  static const std::set<std::string> fixed = {"SIMPLE", "BITPIX", "NAXIS",  "EXTEND",  "XTENSION",
                                              "PCOUNT", "GCOUNT", "BSCALE", "BZERO",   "BLANK",
                                              "END",    "COMMENT", "HISTORY", "CONTINUE", "HIERARCH", ""};
  if (fixed.count(key)) return true;
  if (key.size() > 5 && key.compare(0, 5, "NAXIS") == 0)
    return key.find_first_not_of("0123456789", 5) == std::string::npos;
  return false;
}

bool printable_ascii(const std::string& s) {
  for (char c : s)
    if (c < 0x20 || c > 0x7e) return false;
  return true;
}

// HIERARCH cards hold "HIERARCH <key> = <value>" in 80 characters; 40 leaves
// room for a number or a short string.
constexpr size_t kMaxKeyLength = 40;

void check_card(const std::string& path, const Card& card) {
  const std::string at = "cannot write " + quoted(path) + ": header key " + quoted(card.key);
  if (card.key.empty() || card.key.size() > kMaxKeyLength ||
      card.key.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") != std::string::npos)
    throw std::invalid_argument(at + ": keys must be 1 to " + std::to_string(kMaxKeyLength) +
                                " characters of A-Z, 0-9, '-' and '_'");
  if (is_structural(card.key))
    throw std::invalid_argument(at + ": reserved for the data layout; choose another key");
  if (const double* d = std::get_if<double>(&card.value); d && !std::isfinite(*d))
    throw std::invalid_argument(at + ": value " + value_text(*d) + "; FITS header numbers must be finite");
  if (const std::string* s = std::get_if<std::string>(&card.value); s && !printable_ascii(*s))
    throw std::invalid_argument(at + ": string value holds a character outside printable ASCII");
  if (!printable_ascii(card.comment))
    throw std::invalid_argument(at + ": comment holds a character outside printable ASCII");
}

// The fewest significant digits (15 to 17) that read back as the same double:
// headers stay readable ("6.33E-07") and still round-trip exactly.
int round_trip_digits(double v) {
  for (int digits = 15; digits < 17; ++digits) {
    char text[40];
    std::snprintf(text, sizeof text, "%.*G", digits, v);
    if (std::strtod(text, nullptr) == v) return digits;
  }
  return 17;
}

void write_card(fitsfile* f, const std::string& path, const Card& card) {
  int status = 0;
  char* comment = const_cast<char*>(card.comment.c_str());  // cfitsio is not const-correct
  if (const double* d = std::get_if<double>(&card.value)) {
    fits_write_key_dbl(f, card.key.c_str(), *d, -round_trip_digits(*d), comment, &status);
  } else if (const long* l = std::get_if<long>(&card.value)) {
    long v = *l;
    fits_write_key(f, TLONG, card.key.c_str(), &v, comment, &status);
  } else {
    const std::string& s = std::get<std::string>(card.value);
    fits_write_key_longstr(f, card.key.c_str(), s.c_str(), comment, &status);
  }
  if (status) fail_write(path, "header key " + quoted(card.key), status);
}

}  // namespace

// The writer behind write_image, write_cube, write_field and CubeWriter: the
// header first, then the planes one at a time. Each plane is checked just
// before it is written, so bad data found late still leaves no file
// (AtomicFile removes the temporary).
struct CubeWriter::Impl {
  std::string path;
  long nx = 0, ny = 0, nplanes = 0, written = 0;
  bool cube = true;
  AtomicFile out;
  FitsPtr file;

  Impl(const std::string& p, long x, long y, long planes, bool is_cube, const std::vector<Card>& header)
      : path(p), nx(x), ny(y), nplanes(planes), cube(is_cube), out(p) {
    fitsfile* raw = nullptr;
    int status = 0;
    fits_create_diskfile(&raw, out.temp_path().c_str(), &status);
    if (status) fail_write(path, "cannot create " + ("'" + out.temp_path() + "'"), status);
    file.reset(raw);
    long axes[3] = {nx, ny, nplanes};
    fits_create_img(file.get(), DOUBLE_IMG, cube ? 3 : 2, axes, &status);
    if (status) fail_write(path, "image header", status);
    for (const Card& card : header) write_card(file.get(), path, card);
  }

  void write(const double* data) {
    const long n = nx * ny, p = written;
    if (long bad = first_nonfinite(data, n); bad >= 0)
      throw std::invalid_argument("cannot write " + ("'" + path + "'") + ": value " + value_text(data[bad]) + " at " +
                                  where(cube ? p : -1, bad, nx) + "; only finite values can be written");
    int status = 0;
    LONGLONG first[3] = {1, 1, p + 1};
    fits_write_pixll(file.get(), TDOUBLE, first, n, const_cast<double*>(data), &status);
    if (status) fail_write(path, "pixel data", status);
    ++written;
  }

  void commit() {
    if (written != nplanes)
      throw std::logic_error("cannot write " + ("'" + path + "'") + ": " + std::to_string(written) + " of " +
                             std::to_string(nplanes) + " planes written");
    // Close before the rename, so the data are flushed and errors seen.
    int status = 0;
    fits_close_file(file.release(), &status);
    if (status) fail_write(path, "closing the file", status);
    out.commit();
  }
};

namespace {

// Checks shape and header before anything is created.
void check_layout(const std::string& path, long nx, long ny, long nplanes, bool cube, const std::vector<Card>& header) {
  if (nx < 1 || ny < 1 || nplanes < 1)
    throw std::invalid_argument("cannot write " + quoted(path) + ": empty data of shape " +
                                shape_text(cube ? std::vector<long>{nx, ny, nplanes} : std::vector<long>{nx, ny}) +
                                "; every axis must be >= 1");
  for (const Card& card : header) check_card(path, card);
}

// Hands out plane p (x fastest, nx * ny doubles) to the writer.
using PlaneSource = std::function<const double*(long p)>;

// Write nplanes planes of ny x nx; a 2-D image when `cube` is false.
void write_fits(const std::string& path, long nx, long ny, long nplanes, bool cube,
                const std::vector<Card>& header, const PlaneSource& plane) {
  check_layout(path, nx, ny, nplanes, cube, header);
  CubeWriter::Impl w(path, nx, ny, nplanes, cube, header);
  for (long p = 0; p < nplanes; ++p) w.write(plane(p));
  w.commit();
}

// Open `path` on the first HDU that holds image data (a primary HDU may be
// empty, with the image in an extension).
FitsPtr open_data_hdu(const std::string& path) {
  // The system's reason ("No such file or directory") says more than
  // cfitsio's "could not open the named file".
  if (::access(path.c_str(), R_OK) != 0)
    throw std::invalid_argument("cannot read " + quoted(path) + ": " + std::strerror(errno));
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw std::invalid_argument("cannot read " + quoted(path) + ": it is a folder; expected a FITS file");
  fitsfile* raw = nullptr;
  int status = 0;
  fits_open_diskfile(&raw, path.c_str(), READONLY, &status);
  if (status) fail_read(path, "cannot open as FITS", status);
  FitsPtr file(raw);
  for (;;) {
    int type = 0, naxis = 0;
    fits_get_hdu_type(file.get(), &type, &status);
    if (type == IMAGE_HDU) fits_get_img_dim(file.get(), &naxis, &status);
    if (status) fail_read(path, "HDU header", status);
    if (type == IMAGE_HDU && naxis > 0) return file;
    fits_movrel_hdu(file.get(), 1, nullptr, &status);
    if (status == END_OF_FILE) {
      fits_clear_errmsg();
      throw std::invalid_argument("cannot read " + quoted(path) + ": no HDU holds image data");
    }
    if (status) fail_read(path, "moving to the next HDU", status);
  }
}

// Axis lengths in FITS order (NAXIS1 first), checked against the file: the
// data the header promises must be there before anything is allocated for
// them (a few bytes of header could otherwise claim gigabytes).
std::vector<long> image_axes(fitsfile* f, const std::string& path) {
  int status = 0, naxis = 0, bitpix = 0;
  fits_get_img_dim(f, &naxis, &status);
  std::vector<long> axes(static_cast<size_t>(naxis));
  if (naxis > 0) fits_get_img_size(f, naxis, axes.data(), &status);
  fits_get_img_type(f, &bitpix, &status);
  LONGLONG head = 0, data = 0, end = 0;
  fits_get_hduaddrll(f, &head, &data, &end, &status);
  if (status) fail_read(path, "image size", status);
  double bytes = std::abs(bitpix) / 8.0;
  for (long a : axes) bytes *= static_cast<double>(a);
  std::error_code ec;
  const double size = static_cast<double>(std::filesystem::file_size(path, ec));
  int compressed = fits_is_compressed_image(f, &status);  // a table underneath: sizes differ
  if (!ec && !compressed && static_cast<double>(data) + bytes > size)
    throw std::invalid_argument(quoted(path) + ": the header promises data of shape " + shape_text(axes) + ", " +
                                std::to_string(std::abs(bitpix) / 8) + " bytes each (" + number_text(bytes) +
                                " bytes), but the file holds " + number_text(size - static_cast<double>(data)) +
                                " bytes after its header: truncated or not a FITS image");
  return axes;
}

// Read plane p (0 for a 2-D image) and check it is finite.
Image read_plane(fitsfile* f, const std::string& path, long nx, long ny, long p, bool cube) {
  Image plane(ny, nx);
  int status = 0, any_null = 0;
  LONGLONG first[3] = {1, 1, p + 1};
  // A null `nulval` turns off cfitsio's null substitution: NaN stays NaN and
  // is caught below.
  fits_read_pixll(f, TDOUBLE, first, nx * ny, nullptr, plane.data(), &any_null, &status);
  if (status) fail_read(path, "pixel data", status);
  if (long bad = first_nonfinite(plane.data(), nx * ny); bad >= 0)
    throw std::invalid_argument(quoted(path) + ": value " + value_text(plane.data()[bad]) + " at " +
                                where(cube ? p : -1, bad, nx) + "; only finite values are allowed");
  return plane;
}

[[noreturn]] void fail_shape(const std::string& path, const std::string& expected, const std::vector<long>& axes) {
  throw std::invalid_argument(quoted(path) + ": expected " + expected + ", found " + shape_text(axes));
}

std::string key_list(const Header& header) {
  if (header.empty()) return "none";
  std::string s;
  for (const auto& [key, value] : header) s += (s.empty() ? "" : ", ") + key;
  return s;
}

const CardValue& find_key(const Header& header, const std::string& path, const std::string& key) {
  auto it = header.find(key);
  if (it == header.end())
    throw std::invalid_argument(quoted(path) + ": header key " + quoted(key) + " not found; keys present: " +
                                key_list(header));
  return it->second;
}

}  // namespace

void write_image(const std::string& path, const Image& image, const std::vector<Card>& header) {
  write_fits(path, image.cols(), image.rows(), 1, false, header, [&](long) { return image.data(); });
}

void write_cube(const std::string& path, const std::vector<Image>& planes, const std::vector<Card>& header) {
  if (planes.empty())
    throw std::invalid_argument("cannot write " + quoted(path) + ": a cube needs at least one plane, got 0");
  const long nx = planes[0].cols(), ny = planes[0].rows();
  for (size_t p = 1; p < planes.size(); ++p)
    if (planes[p].cols() != nx || planes[p].rows() != ny)
      throw std::invalid_argument("cannot write " + quoted(path) + ": plane " + std::to_string(p) + " has shape " +
                                  shape_text({planes[p].cols(), planes[p].rows()}) + ", plane 0 has " +
                                  shape_text({nx, ny}) + "; all planes must have one shape");
  write_fits(path, nx, ny, static_cast<long>(planes.size()), true, header,
             [&](long p) { return planes[static_cast<size_t>(p)].data(); });
}

void write_field(const std::string& path, const Field& field, const std::vector<Card>& header) {
  Image part(field.rows(), field.cols());
  write_fits(path, field.cols(), field.rows(), 2, true, header, [&](long p) {
    if (p == 0)
      part = field.real();
    else
      part = field.imag();
    return part.data();
  });
}

Image read_image(const std::string& path, Shape shape) {
  FitsPtr file = open_data_hdu(path);
  const std::vector<long> axes = image_axes(file.get(), path);
  if (axes.size() != 2)
    fail_shape(path, shape == Shape::square ? "a 2-D square image of shape (N, N)" : "a 2-D image of shape (Ny, Nx)",
               axes);
  if (shape == Shape::square && axes[0] != axes[1]) fail_shape(path, "a square image of shape (N, N)", axes);
  return read_plane(file.get(), path, axes[0], axes[1], 0, false);
}

std::vector<Image> read_cube(const std::string& path, Shape shape, long planes) {
  const CubeReader reader(path, shape, planes);
  std::vector<Image> out;
  out.reserve(static_cast<size_t>(reader.planes()));
  for (long p = 0; p < reader.planes(); ++p) out.push_back(reader.read(p));
  return out;
}

Field read_field(const std::string& path) {
  FitsPtr file = open_data_hdu(path);
  const std::vector<long> axes = image_axes(file.get(), path);
  if (axes.size() != 3 || axes[2] != 2 || axes[0] != axes[1])
    fail_shape(path, "a complex field cube of shape (2, N, N)", axes);
  const Image re = read_plane(file.get(), path, axes[0], axes[1], 0, true);
  const Image im = read_plane(file.get(), path, axes[0], axes[1], 1, true);
  Field field(re.rows(), re.cols());
  field.real() = re;
  field.imag() = im;
  return field;
}

Header read_header(const std::string& path) {
  FitsPtr file = open_data_hdu(path);
  fitsfile* f = file.get();
  int status = 0, count = 0;
  fits_get_hdrspace(f, &count, nullptr, &status);
  if (status) fail_read(path, "header", status);
  Header header;
  for (int i = 1; i <= count; ++i) {
    char key[FLEN_KEYWORD] = {}, value[FLEN_VALUE] = {}, comment[FLEN_COMMENT] = {};
    fits_read_keyn(f, i, key, value, comment, &status);
    if (status) fail_read(path, "header card " + std::to_string(i), status);
    if (is_structural(key) || header.count(key)) continue;
    char type = 0;
    int type_status = 0;
    fits_get_keytype(value, &type, &type_status);
    if (type_status) {  // a key with no value: nothing to report
      fits_clear_errmsg();
      continue;
    }
    // Reading by name lets cfitsio parse the forms FITS allows (1.0D-7, long
    // strings over CONTINUE cards, T / F).
    if (type == 'C') {
      char* text = nullptr;
      fits_read_key_longstr(f, key, &text, nullptr, &status);
      if (status) fail_read(path, "header key " + quoted(key), status);
      header.emplace(key, std::string(text));
      fits_free_memory(text, &status);
    } else if (type == 'L') {
      int flag = 0;
      fits_read_key_log(f, key, &flag, nullptr, &status);
      header.emplace(key, static_cast<long>(flag));
    } else if (type == 'I') {
      LONGLONG v = 0;
      fits_read_key_lnglng(f, key, &v, nullptr, &status);
      if (status == NUM_OVERFLOW) {  // wider than long: keep it as a number
        status = 0;
        fits_clear_errmsg();
        double d = 0;
        fits_read_key_dbl(f, key, &d, nullptr, &status);
        header.emplace(key, d);
      } else {
        header.emplace(key, static_cast<long>(v));
      }
    } else if (type == 'F') {
      double d = 0;
      fits_read_key_dbl(f, key, &d, nullptr, &status);
      header.emplace(key, d);
    } else {  // complex values: kept as their text
      header.emplace(key, std::string(value));
    }
    if (status) fail_read(path, "header key " + quoted(key), status);
  }
  return header;
}

double read_key_double(const std::string& path, const std::string& key) {
  const Header header = read_header(path);
  const CardValue& v = find_key(header, path, key);
  if (const double* d = std::get_if<double>(&v)) return *d;
  if (const long* l = std::get_if<long>(&v)) return static_cast<double>(*l);
  throw std::invalid_argument(quoted(path) + ": header key " + quoted(key) + " is the string " +
                              quoted(std::get<std::string>(v)) + "; expected a number");
}

long read_key_long(const std::string& path, const std::string& key) {
  const Header header = read_header(path);
  const CardValue& v = find_key(header, path, key);
  if (const long* l = std::get_if<long>(&v)) return *l;
  if (const double* d = std::get_if<double>(&v))
    throw std::invalid_argument(quoted(path) + ": header key " + quoted(key) + " is the real number " +
                                number_text(*d) + "; expected an integer");
  throw std::invalid_argument(quoted(path) + ": header key " + quoted(key) + " is the string " +
                              quoted(std::get<std::string>(v)) + "; expected an integer");
}

std::string read_key_string(const std::string& path, const std::string& key) {
  const Header header = read_header(path);
  const CardValue& v = find_key(header, path, key);
  if (const std::string* s = std::get_if<std::string>(&v)) return *s;
  throw std::invalid_argument(quoted(path) + ": header key " + quoted(key) + " is a number; expected a string");
}

CubeWriter::CubeWriter(const std::string& path, long nx, long ny, long planes, const std::vector<Card>& header) {
  check_layout(path, nx, ny, planes, true, header);
  impl_ = std::make_unique<Impl>(path, nx, ny, planes, true, header);
}

CubeWriter::~CubeWriter() = default;

void CubeWriter::write(const Image& plane) {
  if (plane.cols() != impl_->nx || plane.rows() != impl_->ny)
    throw std::invalid_argument("cannot write " + ("'" + impl_->path + "'") + ": plane " + std::to_string(impl_->written) +
                                " has shape " + shape_text({plane.cols(), plane.rows()}) + ", the cube's are " +
                                shape_text({impl_->nx, impl_->ny}));
  if (impl_->written >= impl_->nplanes)
    throw std::logic_error("cannot write " + ("'" + impl_->path + "'") + ": more planes than the " +
                           std::to_string(impl_->nplanes) + " of the cube");
  impl_->write(plane.data());
}

void CubeWriter::commit() { impl_->commit(); }

CubeReader::CubeReader(const std::string& path, Shape shape, long planes) : path_(path) {
  FitsPtr file = open_data_hdu(path);
  axes_ = image_axes(file.get(), path);
  const std::string p_text = planes > 0 ? std::to_string(planes) : "P";
  const std::string yx_text = shape == Shape::square ? "N, N" : "Ny, Nx";
  if (axes_.size() != 3 || (planes > 0 && axes_[2] != planes) || (shape == Shape::square && axes_[0] != axes_[1]))
    fail_shape(path, "an image cube of shape (" + p_text + ", " + yx_text + ")", axes_);
  file_ = file.release();
}

CubeReader::~CubeReader() { FitsCloser()(static_cast<fitsfile*>(file_)); }

Image CubeReader::read(long p) const {
  return read_plane(static_cast<fitsfile*>(file_), path_, axes_[0], axes_[1], p, true);
}

std::vector<long> data_shape(const std::string& path) {
  FitsPtr file = open_data_hdu(path);
  return image_axes(file.get(), path);
}

}  // namespace nlcwfs::io
