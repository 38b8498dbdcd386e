// SPDX-License-Identifier: GPL-3.0-or-later
// Property: whatever the studio's editors let you save reopens unchanged, and whatever they
// refuse to save the core refuses too (one validate() for the file, the editors and save).
#include <QTest>
#include <random>

#include "dualcrane/config.hpp"
#include "test_mainwindow_support.hpp"

using namespace dualcrane;
using dualcrane::testing::Studio;

class SaveReopenTest : public QObject {
  Q_OBJECT

 private slots:
  void randomEditsThatSaveReopenUnchanged() {
    Studio s(false);
    QVERIFY(s.waitSettled());
    const auto editors = s->findChildren<FieldEditor*>();
    QVERIFY(editors.size() > 10);
    std::mt19937 rng(20261216);
    std::uniform_int_distribution<qsizetype> pick(0, editors.size() - 1);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int saved = 0, refused = 0;
    for (int step = 0; step < 150; ++step) {
      FieldEditor* e = editors[pick(rng)];
      if (!e->isEnabled()) continue;
      const FieldSpec& spec = e->spec();
      // Mostly near the value or the range's ends (where limits disagree), sometimes wild.
      const double current = e->value();
      double v = current;
      const double r = unit(rng);
      if (spec.has_range && r < 0.3) {
        const double end = unit(rng) < 0.5 ? spec.min : spec.max;
        const double dir = unit(rng) < 0.5 ? -1.0 : 1.0;
        v = unit(rng) < 0.5 ? end : std::nextafter(end, dir * 1e300);
      } else if (r < 0.8) {
        v = current * (0.5 + unit(rng)) + (unit(rng) - 0.5) * 0.1;
      } else {
        v = (unit(rng) - 0.5) * std::pow(10.0, 6 * unit(rng));
      }
      s.type(spec.key, v);
      const QString path = s.dir.filePath(QStringLiteral("case%1.json").arg(step));
      QString error;
      const Config edited = s->editedConfig();
      if (!s->saveConfig(path, &error)) {
        ++refused;
        // Refused by the studio means refused by the core: no second, stricter rule.
        QVERIFY2(!validate(edited).empty(), qPrintable(spec.key + QStringLiteral(": ") + error));
        // The operator puts the field back, as after any refused save; otherwise one bad field
        // would refuse every later save and the property would stop being tested.
        s.type(spec.key, current);
        continue;
      }
      ++saved;
      Config reopened;
      try {
        reopened = load_config(path.toStdString());
      } catch (const std::exception& x) {
        QFAIL(qPrintable(QStringLiteral("saved after %1 = %2 but does not load: %3")
                             .arg(spec.key)
                             .arg(v, 0, 'g', 17)
                             .arg(QString::fromUtf8(x.what()))));
      }
      QCOMPARE(QString::fromStdString(to_json_text(reopened)),
               QString::fromStdString(to_json_text(edited)));
      // And the studio opens it to the same editors.
      QVERIFY2(s->openConfig(path, &error), qPrintable(error));
      QCOMPARE(QString::fromStdString(to_json_text(s->editedConfig())),
               QString::fromStdString(to_json_text(edited)));
    }
    // Both outcomes happened, so the property was tested both ways.
    QVERIFY2(saved > 10, qPrintable(QString::number(saved)));
    QVERIFY2(refused > 10, qPrintable(QString::number(refused)));
  }

  void aBadValueIsNotRoundedIntoAGoodOne() {
    Studio s(false);
    QVERIFY(s.waitSettled());
    s.type(QStringLiteral("crane.rope_length"), 500.0000001);
    FieldEditor* e = s->fieldEditor(QStringLiteral("crane.rope_length"));
    QVERIFY(e->hasIssue());
    QVERIFY2(e->issue().contains(QStringLiteral("= 500.0000001 m is out of range")),
             qPrintable(e->issue()));
    QVERIFY2(e->issue().contains(QStringLiteral("0 < l ≤ 500 m")), qPrintable(e->issue()));
  }
};

QTEST_MAIN(SaveReopenTest)
#include "test_save_reopen.moc"
