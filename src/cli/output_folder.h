#pragma once
// Outputs never replace other outputs silently (issue 13). A command that writes a folder (run,
// mc, stress, render --frames) takes it only if it is empty or absent, or if the command continues
// what is there (mc and stress --resume, which then check it is the same campaign). Otherwise it is
// refused, naming what is there; with --force, every file the tool writes there (its outputs, stale
// reports, plots, case and render folders, frames, temporaries) is removed first, and anything else
// the folder holds is left alone.
#include <string>

namespace chutesim::cli {

struct FolderPolicy {
  bool resume = false;  // the command continues what is there
  bool force = false;   // clear the tool's files first
};

// Throws FolderBusy (exit 2) for a folder holding outputs the command may not replace; otherwise
// clears them if forced. Never follows a symbolic link out of the folder. Then makes the folder
// (with its parents) and checks it can be written, so that an output path no file can be written
// to is refused in one line before any work (issue 17).
void claimOutputFolder(const std::string& dir, const std::string& command, FolderPolicy policy);

// Makes `dir` (with its parents) and checks this process may write in it; FolderBusy (exit 2)
// naming the folder and the reason otherwise.
void makeOutputFolder(const std::string& dir);

}  // namespace chutesim::cli
