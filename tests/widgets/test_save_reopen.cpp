// SPDX-License-Identifier: GPL-3.0-or-later
// Property: whatever the studio's editors let you save reopens unchanged, and whatever they
// refuse to save the core refuses too (one validate() for the file, the editors and save).
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QTableWidget>
#include <QTest>
#include <random>

#include "dualcrane/config.hpp"
#include "dualcrane/widgets/design_panel.hpp"
#include "dualcrane/widgets/impulse_table.hpp"
#include "test_mainwindow_support.hpp"

using namespace dualcrane;
using dualcrane::testing::Studio;

class SaveReopenTest : public QObject {
  Q_OBJECT

 private slots:
  void randomEditsThatSaveReopenUnchanged() {
    Studio s(false);
    QVERIFY(s.waitSettled());
    // The case's fields (the Drives tab's target and the sweep's steps are FieldEditors too).
    QList<FieldEditor*> editors;
    for (FieldEditor* e : s->findChildren<FieldEditor*>()) {
      if (s->fieldEditor(e->key()) == e) editors << e;
    }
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

  // The custom impulses are edited in the impulse table, cell by cell through its editor, and
  // by adding and removing rows. The same property as for the fields: what saves reopens
  // unchanged, what is refused the core refuses, and the refusal is shown at the table.
  void customImpulsesEditedInTheTableSaveReopenUnchanged() {
    Studio s(true);
    QVERIFY(s.waitSettled());
    ImpulseTable* t = s->impulseTable();
    QTableWidget* cells = t->table();
    QVERIFY(!t->isEditable());
    s->designPanel()->setShaperType(ShaperType::Custom);
    QVERIFY(t->isEditable());
    // It starts from the shaper shown, ZVD's three impulses, so the case is valid at once.
    QCOMPARE(cells->rowCount(), 3);
    QVERIFY(s.waitSettled());
    QCOMPARE(s->shownPreview()->config.shaper.type, ShaperType::Custom);
    QVERIFY(t->issueText().isEmpty());

    // As a user types it: open the cell's editor, type, Enter.
    const auto typeCell = [&](int row, int column, double v) {
      cells->setCurrentCell(row, column);
      cells->editItem(cells->item(row, column));
      // A closed editor is hidden until it is deleted: the open one is the visible one.
      QDoubleSpinBox* editor = nullptr;
      for (auto* e : cells->viewport()->findChildren<QDoubleSpinBox*>()) {
        if (e->isVisible()) editor = e;
      }
      if (!editor) qFatal("no editor for cell %d,%d", row, column);
      editor->setValue(v);
      QTest::keyClick(editor, Qt::Key_Return);
      // The delegate commits what Enter confirmed by a queued call.
      QCoreApplication::processEvents();
      if (editor->isVisible()) qFatal("the editor of cell %d,%d stayed open", row, column);
    };
    const auto valueAt = [&](int row, int column) {
      return cells->item(row, column)->data(ImpulseTable::ValueRole).toDouble();
    };

    std::mt19937 rng(20261221);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int saved = 0, refused = 0;
    Config good = s->editedConfig();
    for (int step = 0; step < 60; ++step) {
      const int rows = cells->rowCount();
      const double r = unit(rng);
      if (r < 0.1 || rows == 0) {
        t->addButton()->click();
      } else if (r < 0.2 && rows > 1) {
        cells->setCurrentCell(static_cast<int>(unit(rng) * rows), 0);
        t->removeButton()->click();
      } else if (r < 0.55) {
        // An amplitude: near its value, the one that makes the sum 1 again, or wild.
        const int row = static_cast<int>(unit(rng) * rows);
        double rest = 0;
        for (int i = 0; i < rows; ++i) rest += i == row ? 0.0 : valueAt(i, 1);
        const double q = unit(rng);
        typeCell(row, 1,
                 q < 0.5   ? 1.0 - rest
                 : q < 0.8 ? valueAt(row, 1) * (0.5 + unit(rng))
                           : (unit(rng) - 0.5) * 4);
      } else {
        // A time: moved a little, onto its neighbour's (a tie), the first one off 0, or wild.
        const int row = static_cast<int>(unit(rng) * rows);
        const double q = unit(rng);
        double v = valueAt(row, 0) + (unit(rng) - 0.3) * 0.8;
        if (q < 0.15 && row > 0) v = valueAt(row - 1, 0);
        if (q > 0.9) v = (unit(rng) - 0.2) * 2000;
        typeCell(row, 0, v);
      }
      const Config edited = s->editedConfig();
      // What the table shows is what the case holds, exactly.
      QCOMPARE(static_cast<int>(edited.shaper.times.size()), cells->rowCount());
      for (int i = 0; i < cells->rowCount(); ++i) {
        QCOMPARE(edited.shaper.times[static_cast<std::size_t>(i)], valueAt(i, 0));
        QCOMPARE(edited.shaper.amplitudes[static_cast<std::size_t>(i)], valueAt(i, 1));
      }
      const QString path = s.dir.filePath(QStringLiteral("custom%1.json").arg(step));
      QString error;
      if (!s->saveConfig(path, &error)) {
        ++refused;
        const auto issues = validate(edited);
        QVERIFY2(!issues.empty(), qPrintable(error));
        // Shown at the table, as a field's refusal is at its editor.
        QVERIFY2(t->issueText().contains(QString::fromStdString(issues.front().field)),
                 qPrintable(t->issueText()));
        // Now and then the operator puts the impulses back, as after any refused save.
        if (unit(rng) < 0.5) {
          s->designPanel()->setCustomImpulses(good.shaper.times, good.shaper.amplitudes);
          QVERIFY(t->issueText().isEmpty());
        }
        continue;
      }
      ++saved;
      good = edited;
      QVERIFY(t->issueText().isEmpty());
      // The preview follows the table.
      QVERIFY(s.waitSettled());
      const Shaper& shown = s->shownPreview()->shaped.shaper;
      QString shownText, editedText;
      for (const Impulse& imp : shown.impulses)
        shownText += QStringLiteral(" %1:%2").arg(imp.time, 0, 'g', 12).arg(imp.amplitude);
      for (std::size_t i = 0; i < edited.shaper.times.size(); ++i)
        editedText += QStringLiteral(" %1:%2")
                          .arg(edited.shaper.times[i], 0, 'g', 12)
                          .arg(edited.shaper.amplitudes[i]);
      QVERIFY2(shownText == editedText,
               qPrintable(QStringLiteral("step %1: shown%2, edited%3, shown type %4")
                              .arg(step)
                              .arg(shownText, editedText)
                              .arg(to_string(s->shownPreview()->config.shaper.type))));
      const Config reopened = load_config(path.toStdString());
      QCOMPARE(QString::fromStdString(to_json_text(reopened)),
               QString::fromStdString(to_json_text(edited)));
      QVERIFY2(s->openConfig(path, &error), qPrintable(error));
      QCOMPARE(QString::fromStdString(to_json_text(s->editedConfig())),
               QString::fromStdString(to_json_text(edited)));
      QCOMPARE(cells->rowCount(), static_cast<int>(edited.shaper.times.size()));
    }
    QVERIFY2(saved > 5, qPrintable(QString::number(saved)));
    QVERIFY2(refused > 5, qPrintable(QString::number(refused)));
    s->setWindowModified(false);
  }

  void aBadValueIsNotRoundedIntoAGoodOne() {
    Studio s(false);
    QVERIFY(s.waitSettled());
    FieldEditor* e = s.type(QStringLiteral("crane.rope_length"), 500.0000001);
    QVERIFY(e->hasIssue());
    QVERIFY2(e->issue().contains(QStringLiteral("= 500.0000001 m is out of range")),
             qPrintable(e->issue()));
    QVERIFY2(e->issue().contains(QStringLiteral("0 < l ≤ 500 m")), qPrintable(e->issue()));
  }
};

QTEST_MAIN(SaveReopenTest)
#include "test_save_reopen.moc"
