// The --publish* options as rows of a tool's OptionList (mrt-replay,
// mrt-live): publish_option_rows, parsed by apply_publish_option into the
// PublishOptions held in `member`.
#pragma once

#include "option_help.hpp"
#include "publish_options.hpp"

namespace mrt::publish {

// `refuse_empty`: an empty ADDRESS is refused (mrt-live: it would otherwise
// quietly mean the multicast default).
template <class Options>
void add_publish_options(tools::OptionList<Options>& list, PublishOptions Options::*member, bool refuse_empty) {
  std::vector<tools::OptionRow<Options>> rows = publish_option_rows(member);
  if (refuse_empty)
    for (auto& row : rows) {
      if (row.names.empty() || (row.names.front() != "--publish" && row.names.front() != "--publish-tracked"))
        continue;
      row.spec.handle = [inner = row.spec.handle](const std::string& v, Options& o) -> std::string {
        if (v.empty()) return "expects ADDRESS[:PORT] or :PORT, not an empty text";
        return inner(v, o);
      };
    }
  list.add_rows(std::move(rows));
}

}  // namespace mrt::publish
