// CSV output of simulation runs: header from the first row's column names, full double precision,
// '.' decimal point. The file is written under a temporary name and renamed only by close(), so an
// interrupted run never leaves a file that looks complete.
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace ictl {

/// One row of named values. Vectors expand to prefix1..prefixN.
class CsvRow {
 public:
  void add(const char* name, double value) {
    if (naming_) {
      names_.emplace_back(name);
    }
    values_.push_back(value);
  }

  template <typename Derived>
  void add(const char* prefix, const Eigen::MatrixBase<Derived>& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      if (naming_) {
        names_.push_back(std::string(prefix) + std::to_string(i + 1));
      }
      values_.push_back(static_cast<double>(v(i)));
    }
  }

  const std::vector<std::string>& names() const { return names_; }
  const std::vector<double>& values() const { return values_; }

 private:
  friend class CsvWriter;
  bool naming_ = true;
  std::vector<std::string> names_;
  std::vector<double> values_;
};

class CsvWriter {
 public:
  explicit CsvWriter(std::string path) : path_(std::move(path)), partial_(path_ + ".part") {
    file_ = std::fopen(partial_.c_str(), "w");
    if (file_ == nullptr) {
      throw std::runtime_error("ictl::CsvWriter: cannot open " + partial_ + " for writing");
    }
  }
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  ~CsvWriter() {
    if (file_ != nullptr) {  // not closed: the run failed, leave no complete-looking file
      std::fclose(file_);
      std::remove(partial_.c_str());
    }
  }

  /// The row to fill; call end_row() when it is complete.
  CsvRow& begin_row() {
    row_.values_.clear();
    return row_;
  }

  void end_row() {
    if (row_.naming_) {
      for (std::size_t i = 0; i < row_.names_.size(); ++i) {
        std::fputs(i ? "," : "", file_);
        std::fputs(row_.names_[i].c_str(), file_);
      }
      std::fputc('\n', file_);
      row_.naming_ = false;
    } else if (row_.values_.size() != row_.names_.size()) {
      throw std::logic_error(
          "ictl::CsvWriter: row has a different number of columns than the header");
    }
    char buf[32];
    for (std::size_t i = 0; i < row_.values_.size(); ++i) {
      std::snprintf(buf, sizeof buf, i ? ",%.17g" : "%.17g", row_.values_[i]);
      std::fputs(buf, file_);
    }
    std::fputc('\n', file_);
    ++rows_;
  }

  std::size_t rows() const { return rows_; }
  const std::string& path() const { return path_; }

  /// Flushes and moves the file to its final name.
  void close() {
    if (file_ == nullptr) {
      return;
    }
    const bool ok = std::fclose(file_) == 0;
    file_ = nullptr;
    if (!ok || std::rename(partial_.c_str(), path_.c_str()) != 0) {
      std::remove(partial_.c_str());
      throw std::runtime_error("ictl::CsvWriter: cannot write " + path_);
    }
  }

 private:
  std::string path_;
  std::string partial_;
  std::FILE* file_ = nullptr;
  CsvRow row_;
  std::size_t rows_ = 0;
};

}  // namespace ictl
