#pragma once
// Checked writes (issue 13): every write, flush and close of a file the tool produces is checked,
// and a failure is a WriteError naming the file and the system's reason ("No space left on
// device"), never a success over a torn file. The CLI prints it as one line and exits 1.
//
// OutputFile buffers what it is given and hands it to the system on flush() (appended rows flush
// per row, so a row is on disk or not at all but for a torn tail, which resume cuts), on a full
// buffer, and on close(). A file that is complete only at the end goes through writeAtomically():
// written to a temporary name beside it and renamed into place, so a reader sees the old file or
// the new one, never a part.
#include <stdexcept>
#include <string>
#include <string_view>

namespace chutesim {

constexpr int kExitWriteError = 1;  // an output could not be written (after InputError's 2)

class WriteError : public std::runtime_error {
 public:
  WriteError(const std::string& path, const std::string& reason);
  const std::string& path() const { return m_path; }
  const std::string& reason() const { return m_reason; }

 private:
  std::string m_path, m_reason;
};

class OutputFile {
 public:
  enum class Mode { kTruncate, kAppend };
  OutputFile(const std::string& path, Mode mode = Mode::kTruncate);  // throws WriteError
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();  // closes without a check: call close() on the path that succeeds

  OutputFile& operator<<(std::string_view text);
  void write(std::string_view text);
  void flush();  // hands the buffer to the system; throws WriteError
  void close();  // flush and close; throws WriteError
  const std::string& path() const { return m_path; }

 private:
  std::string m_path;
  std::string m_buffer;
  int m_fd = -1;
};

// Writes `content` to `path` through a temporary file renamed into place; throws WriteError.
void writeAtomically(const std::string& path, std::string_view content);

}  // namespace chutesim
