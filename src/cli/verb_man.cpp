// chutesim man [--out FILE]: the manual page (roff, section 1) written from the verbs' own tables
// (verbs.h), as the help and the shell completion are, so the three always agree.
#include <iostream>
#include <string>

#include "chutesim/version.h"
#include "cli/verbs.h"
#include "core/output_file.h"

namespace chutesim::cli {
namespace {

// Text as roff shows it literally: backslashes and minus signs escaped, a control character at the
// start of a line defused.
std::string roff(const std::string& text) {
  std::string out;
  bool line_start = true;
  for (const char c : text) {
    if (line_start && (c == '.' || c == '\'')) out += "\\&";
    if (c == '\\') out += "\\e";
    else if (c == '-') out += "\\-";
    else out += c;
    line_start = c == '\n';
  }
  return out;
}

std::string manPage() {
  std::string m = ".TH CHUTESIM 1 \"\" \"chutesim " CHUTESIM_VERSION "\" \"User Commands\"\n";
  m += ".SH NAME\nchutesim \\- capsule parachute deployment sandbox and smart drogue release comparison\n";
  m += ".SH SYNOPSIS\n.B chutesim\n.I VERB\n[\n.I ARGS\n]\n.br\n.B chutesim\n\\-\\-version | \\-\\-help\n";
  m += ".SH DESCRIPTION\n" + roff("Flies scene files of a capsule under drogues, pilots and mains (a Bullet multibody "
                                   "of rigid bodies and tension-only risers), compares smart drogue release strategies "
                                   "over Monte Carlo campaigns, renders videos and sweeps riser contact. Each verb "
                                   "below explains itself with chutesim VERB --help.") + "\n";
  m += ".SH VERBS\n";
  for (const Verb& v : verbTable()) {
    const VerbSpec& s = *v.spec;
    m += ".SS " + roff(s.name) + "\n" + roff(s.summary) + "\n.PP\n.nf\n" + roff(verbHelp(s)) + ".fi\n";
  }
  m += ".SH EXIT STATUS\n0 success; 1 a run that did not complete or an output that could not be written; 2 bad "
       "input (a scene, an option, a folder), named on one line; 3 a case stopped on a numerical fault.\n";
  m += ".SH ENVIRONMENT\n.TP\n.B CHUTESIM_DATA_DIR\n" + roff("the folder of the shipped scenes, assets and tools "
                                                           "(default: share/chutesim beside the binary's bin/)") + "\n";
  m += ".SH SEE ALSO\n" + roff("The README and docs/ of the chutesim sources; chutesim completion bash.") + "\n";
  return m;
}

}  // namespace

const VerbSpec kManVerb{
    "man", "print the manual page (roff), written from the verbs' own tables",
    "", Operands::kNone,
    {{"out", "FILE", "write it to FILE instead of the standard output"}},
    "Prints the manual page of chutesim in roff (section 1): every verb with its usage, options and\n"
    "examples, from the same tables as --help and the shell completion.\n",
    {},
    {"chutesim man --out chutesim.1 && man ./chutesim.1"}};

int verbMan(const Arguments& a) {
  if (const auto out = a.value("out")) {
    writeAtomically(*out, manPage());
  } else {
    std::cout << manPage();
  }
  return 0;
}

}  // namespace chutesim::cli
