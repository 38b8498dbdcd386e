// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QColor>
#include <QString>

// The studio's colours by what they mean, one place for all of them: a state that is fine is
// the same green on the drive chip, the verdict and the status bar, and a refusal the same red
// wherever it is shown. Widgets read these roles; no widget spells a colour of its own.
namespace dualcrane::theme {

// States and messages.
inline const QColor kOk{0x18, 0x80, 0x38};           // passed, running, best
inline const QColor kWarning{0xb0, 0x60, 0x00};      // needs attention, not refused
inline const QColor kError{0xb3, 0x26, 0x1e};        // refused, fault, stop
inline const QColor kInfo{0x1a, 0x73, 0xe8};         // neutral emphasis (connected, chosen)
inline const QColor kMuted{0x5f, 0x63, 0x68};        // idle, not connected, secondary text
inline const QColor kErrorBack{0xfc, 0xe8, 0xe6};    // behind a refused value or message
inline const QColor kErrorEdge{0xf4, 0xc7, 0xc3};    // the frame of an error message
inline const QColor kWarningBack{0xfe, 0xf7, 0xe0};  // behind a notice (case locked)
inline const QColor kWarningEdge{0xf9, 0xe0, 0xa0};
inline const QColor kSelectedBack{0xe8, 0xf0, 0xfe};  // the chosen row or card
inline const QColor kEdge{0xc4, 0xc7, 0xc5};          // a plain frame

// The E-STOP button: the error red, darker when pressed.
inline const QColor kEstop{0xc5, 0x22, 0x1f};
inline const QColor kEstopHover{0xd9, 0x30, 0x25};
inline const QColor kEstopDark{0x8c, 0x1d, 0x18};

// Plots: one meaning, one colour across every plot and the animation.
inline const QColor kShaped{0x1a, 0x73, 0xe8};
inline const QColor kUnshaped{0xd9, 0x30, 0x25};
inline const QColor kOtherShapers{0x9a, 0xa0, 0xa6};  // context curves behind the chosen one
inline const QColor kReference{0x5f, 0x63, 0x68};     // nominal lines, tolerances
inline const QColor kMarker{0xe3, 0x74, 0x00};        // the operating point
inline const QColor kGrid{0xe3, 0xe5, 0xe8};
inline const QColor kAxis{0x5f, 0x63, 0x68};
inline const QColor kPlotBack{0xff, 0xff, 0xff};
inline const QColor kLegendBack{0xff, 0xff, 0xff, 225};  // legends and labels over curves
inline const QColor kTrolley1{0x1f, 0x5f, 0xa8};         // the drive plot: trolley 1 …
inline const QColor kTrolley2{0x2c, 0x8c, 0x3c};         // … and trolley 2
inline const QColor kSpacingError{0xc2, 0x3b, 0x22};
// Commanded (the prediction) dashed, actual (measured) solid, in the trolley's colour.
inline constexpr Qt::PenStyle kPredictionStyle = Qt::DashLine;
inline constexpr Qt::PenStyle kMeasuredStyle = Qt::SolidLine;

// One colour per shaper where all are drawn at once (the robustness sweep), in the shaper
// enum's order; after Tableau's ten, which stay apart for the colour-blind.
inline const QColor kShaperColours[] = {{0x80, 0x80, 0x80}, {0x1f, 0x77, 0xb4}, {0xd6, 0x27, 0x28},
                                        {0x2c, 0xa0, 0x2c}, {0xff, 0x7f, 0x0e}, {0x94, 0x67, 0xbd},
                                        {0x8c, 0x56, 0x4b}, {0xe3, 0x77, 0xc2}, {0x17, 0xbe, 0xcf}};
// Colour maps: viridis, perceptually uniform and readable in greyscale prints; cells that
// could not be computed in grey.
inline const QColor kMapStops[] = {{0x44, 0x01, 0x54},
                                   {0x3b, 0x52, 0x8b},
                                   {0x21, 0x91, 0x8c},
                                   {0x5e, 0xc9, 0x62},
                                   {0xfd, 0xe7, 0x25}};
inline const QColor kMapMissing{0xd0, 0xd0, 0xd0};

// The animation's rig.
inline const QColor kSceneBack{0xfb, 0xfc, 0xfd};
inline const QColor kSceneRule{0xc0, 0xc6, 0xce};  // scale ticks
inline const QColor kRail{0x6b, 0x72, 0x7c};
inline const QColor kRailShadow{0xb4, 0xba, 0xc2};
inline const QColor kSteel{0x5a, 0x63, 0x70};      // girder
inline const QColor kSteelDark{0x3a, 0x41, 0x4b};  // girder edge, wheels
inline const QColor kSteelText{0x4a, 0x50, 0x58};
inline const QColor kRope{0x30, 0x30, 0x30};
inline const QColor kTrolleyBody{0xe3, 0xa9, 0x1e};
inline const QColor kTrolleyEdge{0x2b, 0x31, 0x3a};
inline const QColor kInk{0x30, 0x36, 0x3e};  // text drawn on the scene
inline const QColor kShapedRig{0x1f, 0x5f, 0xa8};
inline const QColor kShapedFill{0x8f, 0xb8, 0xe6};
inline const QColor kUnshapedRig{0xc8, 0x5a, 0x12};
inline const QColor kUnshapedFill{0xf2, 0xb0, 0x74};

// "#rrggbb", for style sheets and rich text.
inline QString css(const QColor& c) {
  return c.name(QColor::HexRgb);
}
// "color: #rrggbb;" plus " font-weight: bold;" when `bold`.
inline QString text_style(const QColor& c, bool bold = false) {
  return QStringLiteral("color: %1;%2")
      .arg(css(c), bold ? QStringLiteral(" font-weight: bold;") : QString());
}
// Rich text in a role's colour.
inline QString coloured(const QString& html, const QColor& c) {
  return QStringLiteral("<span style='color:%1'>%2</span>").arg(css(c), html);
}

}  // namespace dualcrane::theme
