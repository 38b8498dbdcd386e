// SPDX-License-Identifier: GPL-3.0-or-later
// The core's parameter table is plain C++ with English text; these markers let lupdate collect
// its labels and descriptions so FieldEditor can show them translated. A text the core changes
// simply shows in English until the catalogue catches up.
#include <QtGlobal>

namespace {
[[maybe_unused]] const char* const kParamTableTexts[] = {
    QT_TRANSLATE_NOOP("dualcrane::ParamTable", "Rope length"),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable", "Rope length (crane 2)"),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable",
                      "Crane 2's rope, trolley to attachment point; the same as crane 1's "
                      "unless set apart."),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable",
                      "Length of each of the two hoist ropes, trolley to attachment point."),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable", "Attachment half-span"),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable",
                      "Half the distance between the two rope attachment points A1, A2 on the "
                      "payload."),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable", "Centre-of-mass offset"),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable",
                      "Distance of the payload's centre of mass from the line A1A2, positive "
                      "away from the trolleys (below the line when the payload is level)."),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable", "Trolley spacing"),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable",
                      "Distance x2 - x1 between the two trolleys at rest."),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable", "Payload mass"),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable", "Mass of the payload carried by both cranes."),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable", "Payload moment of inertia"),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable",
                      "Moment of inertia of the payload about its centre of mass (the paper's "
                      "model has J = 0)."),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable", "Trolley 1 mass"),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable", "Mass of trolley 1; enters only its drive force."),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable", "Trolley 2 mass"),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable", "Mass of trolley 2; enters only its drive force."),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable", "Gravity"),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable", "Gravitational acceleration."),
    // crane_rating_table(): the crane's "Ratings".
    QT_TRANSLATE_NOOP("dualcrane::ParamTable", "Crane 1 rated load"),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable", "Crane 2 rated load"),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable",
                      "Rated load of crane 1 (its hook); with tandem_derating the limit of its "
                      "hook load."),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable",
                      "Rated load of crane 2 (its hook); with tandem_derating the limit of its "
                      "hook load."),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable", "Tandem derating"),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable",
                      "Fraction of its rating each crane may carry in the tandem lift (0.75-0.8 "
                      "is common)."),
    // hoist_param_table(): the Move panel's "Hoist during the move".
    QT_TRANSLATE_NOOP("dualcrane::ParamTable", "Rope length after hoisting (crane 1)"),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable", "Rope length after hoisting (crane 2)"),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable", "Crane 1's rope length at the end of the hoist."),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable", "Crane 2's rope length at the end of the hoist."),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable", "Hoist speed"),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable", "Speed limit of each rope's change of length."),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable", "Hoist acceleration"),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable",
                      "Acceleration limit of each rope's change of length."),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable", "Hoist jerk"),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable", "Jerk limit of the S-curve hoist profile."),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable", "Hoist start"),
    QT_TRANSLATE_NOOP("dualcrane::ParamTable",
                      "When the hoists start, counted from the start of the move."),
};
}  // namespace
