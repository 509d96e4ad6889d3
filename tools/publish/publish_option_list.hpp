// The --publish* options as entries of a tool's OptionList (mrt-replay,
// mrt-live): parsed by apply_publish_option into the PublishOptions held in
// `member`, described by publish_help_text()'s block.
#pragma once

#include "option_table.hpp"
#include "publish_options.hpp"

namespace mrt::publish {

// `refuse_empty`: an empty ADDRESS is refused (mrt-live: it would otherwise
// quietly mean the multicast default).
template <class Options>
void add_publish_options(tools::OptionList<Options>& list, PublishOptions Options::*member, bool refuse_empty) {
  for (const std::string& name : publish_option_names()) {
    tools::OptionSpec<Options> spec{
        true, [member, name, refuse_empty](const std::string& v, Options& o) -> std::string {
          if (refuse_empty && v.empty() && (name == "--publish" || name == "--publish-tracked"))
            return "expects ADDRESS[:PORT] or :PORT, not an empty text";
          return apply_publish_option(name, v, o.*member);
        }};
    list.add(name, "", std::move(spec), "");  // listed by the block below
  }
  list.text(publish_help_text());
}

}  // namespace mrt::publish
