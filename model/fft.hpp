// Complex FFTs behind one interface, KISS FFT always, FFTW when found at build
// time; chosen at run time. Both transforms are unnormalised (the inverse does
// not divide by N): callers fold 1/N^2 into a table they already multiply by
// (the propagator folds it into its transfer function), which saves a pass.
//
// FFTW plans are measured once per machine and kept as wisdom, so every later
// run uses the same plan and gives the same bits (see fft_fftw.cpp); KISS is
// bit-reproducible everywhere and is the default.
#pragma once

#include <memory>
#include <string>

#include "model/field.hpp"

namespace nlcwfs {

enum class FftBackend { kiss, fftw };

FftBackend parse_fft_backend(const std::string& name);  // "kiss" | "fftw"
std::string to_string(FftBackend b);
bool fft_backend_available(FftBackend b);

// 1-D transform of length n on strided data, in place.
class Fft1 {
 public:
  virtual ~Fft1() = default;
  virtual void forward(cplx* data, long stride = 1) = 0;
  virtual void inverse(cplx* data, long stride = 1) = 0;
  virtual int n() const = 0;
};

// 2-D transform of an n x n Field, in place.
class Fft2 {
 public:
  virtual ~Fft2() = default;
  virtual void forward(Field& f) = 0;
  virtual void inverse(Field& f) = 0;
  virtual int n() const = 0;
};

// FFTW wisdom as text: what this process has planned (with the wisdom file
// read first, as planning does), so that another process plans alike. Empty
// without FFTW or with NLCWFS_FFTW_WISDOM=none; importing "" does nothing.
// MPI ranks use it to share rank 0's plans (docs/architecture.md, "The study
// runner"); imported wisdom wins over the file's.
std::string export_fft_wisdom();
void import_fft_wisdom(const std::string& wisdom);

std::unique_ptr<Fft1> make_fft1(FftBackend backend, int n);
std::unique_ptr<Fft2> make_fft2(FftBackend backend, int n);

// fftshift / ifftshift for even n (they coincide): swaps quadrants.
void fftshift(Field& f);
void fftshift(Image& f);

}  // namespace nlcwfs
