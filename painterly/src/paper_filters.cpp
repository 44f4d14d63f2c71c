#include "paper_filters.hpp"

#include "vfd/core/utilities/module_loader.hpp"

namespace vfd::painterly::paper_filters {

const Api& api() {
  using Entry = const Api* (*)();
  static const Api* const loaded =
      reinterpret_cast<Entry>(moduleSymbol("libvfd_painterly_cv.so", "vfd_painterly_cv_api"))();
  return *loaded;
}

}  // namespace vfd::painterly::paper_filters
