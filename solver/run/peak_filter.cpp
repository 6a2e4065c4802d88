#include "run/peak_filter.h"

#include "effects/body/body_output.h"

namespace shelter {

MovingAverage peak_load_filter() {
  return MovingAverage(BodyOutput::kFilterS);
}

}  // namespace shelter
