#include "core/yaml_check.hpp"

#include <yaml.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "core/error.hpp"

namespace sf {

namespace {
void check_yaml_file(const std::string &path)
{
  const std::unique_ptr<FILE, int (*)(FILE *)> file(std::fopen(path.c_str(), "rb"), std::fclose);
  if (!file) throw InputError("-options_file_yaml " + path + ": cannot open: " + std::strerror(errno));
  yaml_parser_t parser;
  if (!yaml_parser_initialize(&parser)) throw InputError("-options_file_yaml " + path + ": cannot set up the YAML parser");
  yaml_parser_set_input_file(&parser, file.get());
  bool done = false;
  while (!done) {
    yaml_event_t event;
    if (!yaml_parser_parse(&parser, &event)) {
      const std::string problem = parser.problem ? parser.problem : "malformed YAML";
      const yaml_mark_t mark = parser.problem_mark;
      yaml_parser_delete(&parser);
      throw InputError("-options_file_yaml " + path + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1) +
                       ": " + problem);
    }
    done = event.type == YAML_STREAM_END_EVENT;
    yaml_event_delete(&event);
  }
  yaml_parser_delete(&parser);
}
} // namespace

void check_yaml_options_files(int argc, char **argv)
{
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "-options_file_yaml") == 0) check_yaml_file(argv[i + 1]);
}

} // namespace sf
