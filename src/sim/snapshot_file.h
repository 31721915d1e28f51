#pragma once
// snapshots.csv: the renderer's input written to a run's folder, so that any recorded run can be
// rendered later (`chutesim render --from DIR`). One row per snapshot; per canopy a block of columns
// named "<label>.<field>" and per riser "<label>.riser.<field>"; numbers in their shortest
// round-trip form, so a re-read snapshot is bit-identical to the recorded one.
#include <string>
#include <vector>

#include "core/output_file.h"
#include "sim/snapshot_sink.h"

namespace chutesim {

class SnapshotFileWriter : public SnapshotSink {
 public:
  explicit SnapshotFileWriter(const std::string& path);  // throws WriteError if unwritable
  void snapshot(const Snapshot& s) override;
  long long rows() const { return m_rows; }
  void close() { m_out.close(); }  // throws WriteError

 private:
  OutputFile m_out;
  std::string m_line;
  long long m_rows = 0;
  bool m_bridles = false;  // the file has the bridle_legs column (decided by its first snapshot)
};

// Every snapshot of a snapshots.csv; throws InputError naming the file and line for anything that is
// not what SnapshotFileWriter writes.
std::vector<Snapshot> readSnapshots(const std::string& path);

// Keeps every snapshot in memory (a render that flies its own case).
class SnapshotRecorder : public SnapshotSink {
 public:
  void snapshot(const Snapshot& s) override { m_all.push_back(s); }
  const std::vector<Snapshot>& all() const { return m_all; }
  std::vector<Snapshot> take() { return std::move(m_all); }

 private:
  std::vector<Snapshot> m_all;
};

}  // namespace chutesim
