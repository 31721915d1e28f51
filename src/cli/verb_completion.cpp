// chutesim completion bash: shell completion written from the verbs' own tables (verbs.h), so it
// offers exactly the verbs and options the parser accepts.
#include <iostream>
#include <string>

#include "cli/verbs.h"

namespace chutesim::cli {
namespace {

// A value name written as choices ("perfect|wind-unaware") completes to them; others to files.
bool isChoiceList(const std::string& value_name) {
  if (value_name.find('|') == std::string::npos) return false;
  for (char c : value_name) {
    if (!(c == '|' || c == '-' || c == '_' || (c >= 'a' && c <= 'z'))) return false;
  }
  return true;
}

std::string spaced(std::string choices) {
  for (char& c : choices) c = c == '|' ? ' ' : c;
  return choices;
}

std::string bashScript() {
  std::string verbs, cases, values;
  for (const Verb& v : verbTable()) {
    verbs += (verbs.empty() ? "" : " ") + v.spec->name;
    std::string opts = "--help";
    for (const OptionDecl& o : v.spec->options) {
      opts += " --" + o.name;
      if (isChoiceList(o.value_name)) {
        values += "    " + v.spec->name + ":--" + o.name + ") COMPREPLY=($(compgen -W \"" + spaced(o.value_name) +
                  "\" -- \"$cur\")); return ;;\n";
      }
    }
    cases += "    " + v.spec->name + ") opts=\"" + opts + "\" ;;\n";
  }
  return "# bash completion for chutesim, written by `chutesim completion bash` from the verbs' tables.\n"
         "#   source <(chutesim completion bash)     or save it under /etc/bash_completion.d/chutesim\n"
         "_chutesim() {\n"
         "  local cur=\"${COMP_WORDS[COMP_CWORD]}\" prev=\"${COMP_WORDS[COMP_CWORD-1]}\" opts=\"\"\n"
         "  if [ \"$COMP_CWORD\" -eq 1 ]; then\n"
         "    COMPREPLY=($(compgen -W \"" + verbs + " --help --version\" -- \"$cur\"))\n"
         "    return\n"
         "  fi\n"
         "  case \"${COMP_WORDS[1]}:$prev\" in\n" + values +
         "  esac\n"
         "  case \"${COMP_WORDS[1]}\" in\n" + cases +
         "  esac\n"
         "  if [[ \"$cur\" == -* ]]; then\n"
         "    COMPREPLY=($(compgen -W \"$opts\" -- \"$cur\"))\n"
         "  else\n"
         "    COMPREPLY=($(compgen -f -- \"$cur\"))\n"
         "  fi\n"
         "}\n"
         "complete -o filenames -F _chutesim chutesim\n";
}

}  // namespace

const VerbSpec kCompletionVerb{
    "completion", "print a shell completion script (bash) written from the verbs' own tables",
    "SHELL", Operands::kOne,
    {},
    "Prints a completion script for SHELL (bash): the verbs, each verb's options, and the choices of\n"
    "an option that has them (--nav, --camera); other values complete as file names. Load it with\n"
    "  source <(chutesim completion bash)\n",
    {},
    {"source <(chutesim completion bash)"}};

int verbCompletion(const Arguments& a) {
  if (a.positional()[0] != "bash") throw UsageError{"knows the bash shell only, not '" + a.positional()[0] + "'"};
  std::cout << bashScript();
  return 0;
}

}  // namespace chutesim::cli
