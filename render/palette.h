#pragma once
#include "render/image.h"

namespace rehab::render {

// Colours shared by the frames, the plots and the report, so a muscle or a
// joint has the same colour everywhere.
namespace palette {
constexpr Rgb kSkin{0.87, 0.68, 0.55};        // the subject's shank (and knee)
constexpr Rgb kShorts{0.20, 0.27, 0.45};      // the thigh, covered
constexpr Rgb kShoe{0.22, 0.23, 0.26};
constexpr Rgb kAluminium{0.70, 0.72, 0.75};   // exoskeleton links, pulleys
constexpr Rgb kStrap{0.12, 0.13, 0.16};
constexpr Rgb kStand{0.36, 0.38, 0.41};
constexpr Rgb kFloor{0.74, 0.73, 0.70};
constexpr Rgb kCable{0.10, 0.10, 0.10};
constexpr Rgb kLoad{0.80, 0.10, 0.12};
constexpr Rgb kGhost{0.20, 0.62, 0.32};       // reference pose
constexpr Rgb kBackgroundTop{0.975, 0.978, 0.985};
constexpr Rgb kBackgroundBottom{0.86, 0.88, 0.91};

// Plot lines (colour-blind safe, Okabe & Ito 2008).
constexpr Rgb kMeasured{0.00, 0.45, 0.70};    // blue
constexpr Rgb kReference{0.10, 0.10, 0.10};   // black, dashed
constexpr Rgb kAnterior{0.84, 0.37, 0.00};    // vermillion
constexpr Rgb kPosterior{0.00, 0.62, 0.45};   // bluish green
constexpr Rgb kCommand{0.80, 0.47, 0.65};     // reddish purple
constexpr Rgb kEnvelope{0.60, 0.60, 0.60};
}  // namespace palette

// Colour of a muscle at `fraction` = pressure / maximum pressure, clamped to
// 0..1: a sequential map from deep blue (deflated) through magenta and
// orange to yellow (full pressure), after matplotlib's "plasma", so that the
// order reads correctly in grey too.
Rgb pressureColour(double fraction);

}  // namespace rehab::render
