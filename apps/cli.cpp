// The command registry and the commands' option kinds on CLI11, with the project's error messages.
#include "apps/cli.hpp"

#include <CLI/CLI.hpp>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <memory>
#include <sstream>

namespace mpyr::cli {

std::vector<Command>& registry() {
  static std::vector<Command> commands;
  return commands;
}

std::string Invocation::command_line() const {
  std::string line = "mpyr ";
  line += command;
  for (const std::string& w : words) {
    const bool plain = !w.empty() && w.find_first_of(" \t\n'\"\\$`") == std::string::npos;
    line += plain ? " " : " '";
    line += w;
    if (!plain) line += "'";
  }
  return line;
}

bool Invocation::given(const std::string& name) const {
  std::string option = "--";
  option += name;
  return app != nullptr && app->count(option) > 0;
}

namespace {

// The help layout: "--name METAVAR   description (default: X)", positionals as NAME, [NAME] or
// NAME..., lower-case headings.
class HelpFormatter : public CLI::Formatter {
 public:
  HelpFormatter() {
    label("Usage", "usage");
    label("OPTIONS", "options");
    label("Positionals", "positional arguments");
    column_width(32);
  }
  std::string make_option_opts(const CLI::Option* opt) const override {
    std::string text;
    if (opt->get_type_size() == 0 || opt->get_type_name().empty()) return text;
    text = " ";
    text += opt->get_type_name();
    return text;
  }
  std::string make_option_desc(const CLI::Option* opt) const override {
    std::string text = opt->get_description();
    if (!opt->get_default_str().empty()) {
      text += " (default: ";
      text += opt->get_default_str();
      text += ")";
    }
    return text;
  }
  std::string make_option_usage(const CLI::Option* opt) const override {
    std::string text = opt->get_expected_min() > 0 ? "" : "[";
    text += opt->get_name(true, false);
    if (opt->get_expected_max() > 1) text += "...";
    if (opt->get_expected_min() == 0) text += "]";
    return text;
  }
};

// The heading of the options in the help (CLI11's group).
const char* const kOptions = "options";

std::string long_name(const std::string& name) {
  std::string text = "--";
  text += name;
  return text;
}

std::string quoted(const std::string& value) {
  std::string text = "'";
  text += value;
  text += "'";
  return text;
}

// The first check of every value option: a word that starts with "--" is the next option, not a
// value (as `--out --iterations 4` would otherwise make "--iterations" the directory).
std::string not_an_option(std::string& value) {
  return value.rfind("--", 0) == 0 ? std::string("expects a value") : std::string();
}

// A value option: given once, `name`'s value through `set` after `check` (an error text, or empty).
CLI::Option* add_value(CLI::App& app, const std::string& name, const std::string& help,
                       const std::string& metavar, const std::string& default_text,
                       std::function<std::string(const std::string&)> check,
                       std::function<void(const std::string&)> set) {
  CLI::Option* option = app.add_option(
      long_name(name),
      [set = std::move(set)](const CLI::results_t& results) {
        set(results.front());
        return true;
      },
      help);
  option->group(kOptions);
  option->type_name(metavar);
  option->default_str(default_text);
  option->multi_option_policy(CLI::MultiOptionPolicy::Throw);
  option->check(CLI::Validator(not_an_option, ""));
  if (check)
    option->check(CLI::Validator(
        [check = std::move(check)](std::string& value) { return check(value); }, ""));
  return option;
}

bool parse_long(const std::string& text, long& value) {
  errno = 0;
  char* end = nullptr;
  value = std::strtol(text.c_str(), &end, 10);
  return errno == 0 && end != text.c_str() && *end == '\0';
}

bool parse_double(const std::string& text, double& value) {
  errno = 0;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return errno == 0 && end != text.c_str() && *end == '\0';
}

std::string number_text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// "a|b|c"
std::string joined(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& w : words) {
    if (!text.empty()) text += "|";
    text += w;
  }
  return text;
}

// The comma-separated items of `text` ("" is one empty item).
std::vector<std::string> items(const std::string& text) {
  std::vector<std::string> parts;
  size_t begin = 0;
  while (true) {
    const size_t end = text.find(',', begin);
    parts.push_back(text.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
    if (end == std::string::npos) return parts;
    begin = end + 1;
  }
}

const CLI::Option* positional_of(const CLI::App& app) {
  const auto found = app.get_options([](const CLI::Option* o) { return o->get_positional(); });
  return found.empty() ? nullptr : found.front();
}

// A word CLI11 set aside that reads as an option: "--name", "--name=value", "-x" (not "-1").
bool option_like(const std::string& word) {
  if (word.size() > 2 && word.rfind("--", 0) == 0) return true;
  return word.size() > 1 && word[0] == '-' && std::isalpha(static_cast<unsigned char>(word[1]));
}

std::string unknown_option(const CLI::App& app, const std::string& command) {
  for (const std::string& word : app.remaining()) {
    if (!option_like(word)) continue;
    std::string message = command;
    message += ": unknown option ";
    message += word.substr(0, word.find('='));
    return message;
  }
  return "";
}

// "<command>: expected N (or N to M) positional argument(s), got K"
std::string positional_count(const CLI::App& app, const std::string& command) {
  const CLI::Option* positional = positional_of(app);
  size_t count = positional ? positional->count() : 0;
  for (const std::string& word : app.remaining())
    if (!option_like(word)) ++count;
  const size_t min_count = positional ? static_cast<size_t>(positional->get_expected_min()) : 0;
  const size_t max_count = positional ? static_cast<size_t>(positional->get_expected_max()) : 0;
  if (count >= min_count && count <= max_count) return "";
  std::ostringstream message;
  message << command << ": expected ";
  if (min_count == max_count)
    message << min_count;
  else
    message << min_count << " to " << max_count;
  message << " positional argument(s), got " << count;
  return message.str();
}

// The option a CLI11 error message starts with ("--name: ...", "--name was ...").
const CLI::Option* named_in(const CLI::App& app, const std::string& what) {
  const CLI::Option* found = nullptr;
  size_t longest = 0;
  for (const CLI::Option* option : app.get_options()) {
    std::string name = option->get_name();
    // FlagOverride names the option without its dashes
    for (const std::string& form : {name, name.substr(name.rfind("--", 0) == 0 ? 2 : 0)}) {
      if (form.empty() || form.size() <= longest || what.size() <= form.size()) continue;
      if (what.compare(0, form.size(), form) == 0 &&
          (what[form.size()] == ':' || what[form.size()] == ' ')) {
        found = option;
        longest = form.size();
      }
    }
  }
  return found;
}

// CLI11's error in the project's words.
std::string message_for(const CLI::App& app, const std::string& command,
                        const CLI::ParseError& error) {
  std::string unknown = unknown_option(app, command);
  if (!unknown.empty()) return unknown;
  const std::string what = error.what();
  const CLI::Option* option = named_in(app, what);
  if (dynamic_cast<const CLI::RequiredError*>(&error) || (option && option->get_positional())) {
    const std::string count = positional_count(app, command);
    if (!count.empty()) return count;
  }
  std::string message = command;
  if (!option) {
    message += ": ";
    message += what;
    return message;
  }
  message += ": option ";
  message += option->get_name();
  if (dynamic_cast<const CLI::ValidationError*>(&error)) {
    // ValidationError(name, text) reads "name: text", the text one of our checks'
    message += " ";
    message += what.substr(option->get_name().size() + 2);
  } else if (option->count() > 1) {
    message += " given twice";
  } else if (option->get_expected_max() == 0) {
    message += " takes no value";
  } else {
    message += " expects a value";
  }
  return message;
}

}  // namespace

CLI::Option* add_flag(CLI::App& app, const std::string& name, bool& target,
                      const std::string& help) {
  CLI::Option* option = app.add_flag(long_name(name), target, help);
  option->group(kOptions);
  option->multi_option_policy(CLI::MultiOptionPolicy::Throw);
  option->disable_flag_override();
  option->default_str("");
  return option;
}

CLI::Option* add_flag(CLI::App& app, const std::string& name, std::function<void()> on_given,
                      const std::string& help) {
  CLI::Option* option = app.add_flag_callback(long_name(name), std::move(on_given), help);
  option->group(kOptions);
  option->multi_option_policy(CLI::MultiOptionPolicy::Throw);
  option->disable_flag_override();
  return option;
}

CLI::Option* add_string(CLI::App& app, const std::string& name, std::string& target,
                        const std::string& help, const std::string& metavar) {
  return add_value(app, name, help, metavar, target, nullptr,
                   [&target](const std::string& value) { target = value; });
}

CLI::Option* add_optional(CLI::App& app, const std::string& name,
                          std::optional<std::string>& target, const std::string& help,
                          const std::string& metavar) {
  return add_value(app, name, help, metavar, target.value_or(""), nullptr,
                   [&target](const std::string& value) { target = value; });
}

CLI::Option* add_text(CLI::App& app, const std::string& name,
                      std::function<void(const std::string&)> set, const std::string& help,
                      const std::string& metavar) {
  return add_value(app, name, help, metavar, "", nullptr, std::move(set));
}

CLI::Option* add_integer(CLI::App& app, const std::string& name, long current, long min, long max,
                         const std::string& help, std::function<void(long)> set) {
  std::ostringstream range;
  range << "an integer in [" << min << ", " << max << "]";
  std::string description = help;
  description += description.empty() ? "" : "; ";
  description += range.str();
  std::string expected = "expects ";
  expected += range.str();
  expected += ", got ";
  return add_value(
      app, name, description, "N", std::to_string(current),
      [=](const std::string& text) {
        long value = 0;
        if (parse_long(text, value) && value >= min && value <= max) return std::string();
        std::string message = expected;
        message += quoted(text);
        return message;
      },
      [set = std::move(set)](const std::string& text) {
        long value = 0;
        parse_long(text, value);
        set(value);
      });
}

CLI::Option* add_number(CLI::App& app, const std::string& name, double& target, double min,
                        double max, const std::string& help) {
  std::string range = "a number in [";
  range += number_text(min);
  range += ", ";
  range += number_text(max);
  range += "]";
  std::string description = help;
  description += description.empty() ? "" : "; ";
  description += range;
  std::string expected = "expects ";
  expected += range;
  expected += ", got ";
  return add_value(
      app, name, description, "X", number_text(target),
      [=](const std::string& text) {
        double value = 0.0;
        if (parse_double(text, value) && value >= min && value <= max) return std::string();
        std::string message = expected;
        message += quoted(text);
        return message;
      },
      [&target](const std::string& text) { parse_double(text, target); });
}

CLI::Option* add_numbers(CLI::App& app, const std::string& name, std::vector<double>& target,
                         const std::string& help) {
  std::string default_text;
  for (const double value : target) {
    if (!default_text.empty()) default_text += ",";
    default_text += number_text(value);
  }
  return add_value(
      app, name, help, "X,Y,...", default_text,
      [](const std::string& text) {
        for (const std::string& item : items(text)) {
          double value = 0.0;
          if (item.empty() || !parse_double(item, value)) {
            std::string message = "expects comma-separated numbers, got ";
            message += quoted(item);
            message += " in ";
            message += quoted(text);
            return message;
          }
        }
        return std::string();
      },
      [&target](const std::string& text) {
        target.clear();
        for (const std::string& item : items(text)) {
          double value = 0.0;
          parse_double(item, value);
          target.push_back(value);
        }
      });
}

CLI::Option* add_choice(CLI::App& app, const std::string& name, std::string& target,
                        const std::vector<std::string>& choices, const std::string& help) {
  const std::string list = joined(choices);
  return add_value(
      app, name, help, list, target,
      [=](const std::string& text) {
        for (const std::string& choice : choices)
          if (choice == text) return std::string();
        std::string message = "expects one of ";
        message += list;
        message += ", got ";
        message += quoted(text);
        return message;
      },
      [&target](const std::string& text) { target = text; });
}

CLI::Option* add_positionals(CLI::App& app, const std::string& name,
                             std::vector<std::string>& target, size_t min_count, size_t max_count,
                             const std::string& help) {
  CLI::Option* option = app.add_option(name, target, help);
  option->expected(static_cast<int>(min_count), static_cast<int>(max_count));
  option->allow_extra_args();  // every positional word lands here; parse checks the count
  option->required(min_count > 0);
  option->type_name("");
  return option;
}

CLI::Option* default_text(CLI::Option* option, const std::string& text) {
  return option->default_str(text);
}

bool parse(CLI::App& app, const std::string& command, const std::vector<std::string>& words) {
  app.formatter(std::make_shared<HelpFormatter>());
  app.allow_extras();  // unknown options and extra positionals: reported below in our words
  if (CLI::Option* help_flag = app.get_help_ptr())
    help_flag->description("print this help and exit")->group(kOptions);
  std::vector<std::string> reversed(words.rbegin(), words.rend());  // CLI11 parses from the back
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    return true;
  } catch (const CLI::CallForAllHelp&) {
    return true;
  } catch (const CLI::ParseError& error) {
    throw UsageError(message_for(app, command, error));
  }
  std::string message = unknown_option(app, command);
  if (message.empty()) message = positional_count(app, command);
  if (!message.empty()) throw UsageError(message);
  return false;
}

std::string help(const CLI::App& app) { return app.help(); }

std::string usage(const CLI::App& app) {
  std::string text = HelpFormatter().make_usage(&app, app.get_name());
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

void parse_words(const std::string& command, const std::vector<std::string>& words,
                 const std::function<void(CLI::App&)>& declare) {
  CLI::App app("", command);
  app.set_help_flag();
  declare(app);
  parse(app, command, words);
}

}  // namespace mpyr::cli
