// SPDX-License-Identifier: GPL-3.0-or-later
// Every text a window shows, for the language tests: labels, buttons, group and dock titles,
// tabs, combo items, placeholders, tooltips, table headers and cells, plot axis titles, legends
// and titles, log lines, menus (and the menus behind buttons), and the window title. Hidden
// widgets count too: a banner or a page shown later must already be in the right language.
#pragma once

#include <qcustomplot.h>

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSet>
#include <QStringList>
#include <QTabBar>
#include <QTextDocument>
#include <QToolButton>
#include <QWidget>

namespace dualcrane::testing {

struct ShownText {
  QString where;  // class and object name, to find it
  QString text;
};

inline QString plain(const QString& text) {
  if (!Qt::mightBeRichText(text)) return text;
  QTextDocument doc;
  doc.setHtml(text);
  return doc.toPlainText();
}

inline QString whereOf(const QObject* o) {
  QString name = QString::fromLatin1(o->metaObject()->className());
  if (!o->objectName().isEmpty()) name += QLatin1Char('#') + o->objectName();
  if (const auto* w = qobject_cast<const QWidget*>(o); w && w->parentWidget()) {
    const QWidget* p = w->parentWidget();
    while (p && p->objectName().isEmpty()) p = p->parentWidget();
    if (p) name += QStringLiteral(" in #") + p->objectName();
  }
  return name;
}

inline void addText(QList<ShownText>& out, const QString& where, const QString& text) {
  const QString t = plain(text).trimmed();
  if (!t.isEmpty()) out.append({where, t});
}

inline void collectMenu(const QMenu* m, const QString& where, QList<ShownText>& out,
                        QSet<const QMenu*>& seen) {
  if (!m || seen.contains(m)) return;
  seen.insert(m);
  addText(out, where, m->title());
  for (const QAction* a : m->actions()) {
    if (a->isSeparator() || !a->isVisible()) continue;
    addText(out, where + QStringLiteral(" ▸ ") + m->title(), a->text());
    addText(out, where + QStringLiteral(" ▸ ") + m->title() + QStringLiteral(" (tooltip)"),
            a->toolTip() == QString(a->text()).remove(QLatin1Char('&')) ? QString() : a->toolTip());
    collectMenu(a->menu(), where, out, seen);
  }
}

inline void collectModel(const QAbstractItemView* v, QList<ShownText>& out) {
  const QAbstractItemModel* m = v->model();
  if (!m) return;
  const QString where = whereOf(v);
  for (const int role : {int(Qt::DisplayRole), int(Qt::ToolTipRole)}) {
    for (int c = 0; c < m->columnCount(); ++c) {
      addText(out, where + QStringLiteral(" header"),
              m->headerData(c, Qt::Horizontal, role).toString());
    }
    for (int r = 0; r < m->rowCount(); ++r) {
      addText(out, where + QStringLiteral(" row header"),
              m->headerData(r, Qt::Vertical, role).toString());
      for (int c = 0; c < m->columnCount(); ++c) {
        addText(out, where, m->index(r, c).data(role).toString());
      }
    }
  }
}

inline void collectPlot(const QCustomPlot* cp, QList<ShownText>& out) {
  auto* p = const_cast<QCustomPlot*>(cp);  // QCustomPlot's getters are not const
  const QString where = whereOf(p);
  for (const QCPAxisRect* r : p->axisRects()) {
    for (const QCPAxis* a : r->axes()) {
      if (a->visible()) addText(out, where + QStringLiteral(" axis"), a->label());
    }
  }
  for (int i = 0; i < p->plottableCount(); ++i) {
    const QCPAbstractPlottable* g = p->plottable(i);
    if (g->visible() && p->legend && p->legend->hasItemWithPlottable(g))
      addText(out, where + QStringLiteral(" legend"), g->name());
  }
  for (int i = 0; i < p->plotLayout()->elementCount(); ++i) {
    if (const auto* t = qobject_cast<const QCPTextElement*>(p->plotLayout()->elementAt(i)))
      addText(out, where + QStringLiteral(" title"), t->text());
  }
  for (int i = 0; i < p->itemCount(); ++i) {
    if (const auto* t = qobject_cast<const QCPItemText*>(p->item(i)); t && t->visible())
      addText(out, where + QStringLiteral(" text"), t->text());
  }
}

// Everything `root` and the widgets inside it show (or will show when they appear).
inline QList<ShownText> shownTexts(const QWidget* root) {
  QList<ShownText> out;
  QSet<const QMenu*> menus;
  QList<const QWidget*> all{root};
  for (const QWidget* w : root->findChildren<QWidget*>()) all << w;
  for (const QWidget* w : all) {
    const QString where = whereOf(w);
    // A QLineEdit's text is what was typed (a host, a device) or a spin box's number.
    if (!qobject_cast<const QMenu*>(w))
      addText(out, where + QStringLiteral(" (tooltip)"), w->toolTip());
    if (w->isWindow()) addText(out, where + QStringLiteral(" (title)"), w->windowTitle());
    if (const auto* l = qobject_cast<const QLabel*>(w)) addText(out, where, l->text());
    if (const auto* b = qobject_cast<const QAbstractButton*>(w)) addText(out, where, b->text());
    if (const auto* b = qobject_cast<const QPushButton*>(w))
      collectMenu(b->menu(), where, out, menus);
    if (const auto* b = qobject_cast<const QToolButton*>(w))
      collectMenu(b->menu(), where, out, menus);
    if (const auto* g = qobject_cast<const QGroupBox*>(w)) addText(out, where, g->title());
    if (const auto* d = qobject_cast<const QDockWidget*>(w)) addText(out, where, d->windowTitle());
    if (const auto* e = qobject_cast<const QLineEdit*>(w))
      addText(out, where, e->placeholderText());
    if (const auto* e = qobject_cast<const QPlainTextEdit*>(w)) {
      for (const QString& line : e->toPlainText().split(QLatin1Char('\n')))
        addText(out, where, line);
    }
    if (const auto* t = qobject_cast<const QTabBar*>(w)) {
      for (int i = 0; i < t->count(); ++i) {
        addText(out, where, t->tabText(i));
        addText(out, where + QStringLiteral(" (tooltip)"), t->tabToolTip(i));
      }
    }
    if (const auto* c = qobject_cast<const QComboBox*>(w)) {
      for (int i = 0; i < c->count(); ++i) addText(out, where, c->itemText(i));
    }
    if (const auto* v = qobject_cast<const QAbstractItemView*>(w)) collectModel(v, out);
    if (const auto* p = qobject_cast<const QCustomPlot*>(w)) collectPlot(p, out);
    if (const auto* mb = qobject_cast<const QMenuBar*>(w)) {
      for (const QAction* a : mb->actions())
        collectMenu(a->menu(), QStringLiteral("menu"), out, menus);
    }
  }
  return out;
}

// The words of `text` that are English: what is left after the allowed identifiers, units,
// numbers, file names, config keys and proper names are taken out. Small on purpose: every
// entry is a name that stays as it is in a Chinese UI.
inline QStringList englishWords(const QString& text) {
  static const QSet<QString> allowed = {
      // Shaper and method names, and the paper's authors
      "ZV", "ZVD", "ZVDD", "EI", "MZV", "Lu", "Wu", "Fang", "Sun",
      // Units and symbols
      "kg", "mm", "ms", "Hz", "rad", "deg", "kN", "Vtol", "res", "max", "min", "cos", "sin", "exp",
      "res", "dB", "kg·m²",
      // Protocols, file formats, keys and programs
      "Modbus", "TCP", "RTU", "CiA", "ABB", "PROFIdrive", "OFF", "CSV", "PNG", "PDF", "JSON", "Esc",
      "Ctrl", "Shift", "Enter", "Tab", "PgUp", "PgDn", "Alt", "F1", "F12", "E-STOP", "STOP",
      "dualcrane", "GNU", "GPL", "Qt", "IP", "ID", "USB", "tty", "ttyUSB", "dev", "localhost",
      "baud", "Baud", "CW", "SW", "ESTOP", "Linux", "evdev",
      // Move profiles and their keys as the config file spells them (the case stamp on plots)
      "exponential", "trapezoid", "scurve", "alpha", "beta",
      // A language's own name in the language menu
      "English"};
  QString t = text;
  t.remove(QLatin1Char('&'));
  t.remove(QStringLiteral("dualcrane studio"));  // the program's name
  // Files, paths, dotted config keys (drives[0].limits.travel_max_m too) and identifiers with
  // underscores are names, not words.
  static const QRegularExpression names(QStringLiteral(
      "[\\w/.~-]*\\.(json|csv|txt|png|pdf)\\b|(/[\\w.-]+)+|\\b\\w+\\[\\w*\\](\\.\\w+)+|"
      "\\b[A-Za-z0-9_]+(\\.[A-Za-z0-9_]+)+\\b|\\b\\w*_\\w*\\b|0x[0-9A-Fa-f]+|"
      "--[\\w-]+|\\bdualcrane-\\w+"));
  t.replace(names, QStringLiteral(" "));
  static const QRegularExpression word(QStringLiteral("[A-Za-z][A-Za-z'’-]*[A-Za-z]"));
  QStringList found;
  for (auto it = word.globalMatch(t); it.hasNext();) {
    const QString w = it.next().captured();
    if (!allowed.contains(w)) found << w;
  }
  return found;
}

inline bool hasChinese(const QString& raw) {
  QString text = raw;
  text.remove(QStringLiteral("简体中文"));  // the language menu names each language in itself
  for (const QChar c : text) {
    if (c.unicode() >= 0x4E00 && c.unicode() <= 0x9FFF) return true;
  }
  return false;
}

}  // namespace dualcrane::testing
