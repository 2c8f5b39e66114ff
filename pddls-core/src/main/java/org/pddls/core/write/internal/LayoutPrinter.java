package org.pddls.core.write.internal;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.List;

/**
 * Prints {@link Sx} trees to an {@link Appendable}: a node goes on one line when it fits in the line width,
 * otherwise it breaks one item per line. Measuring gives up as soon as the budget is exceeded, so each node
 * costs at most a line's worth of work to measure and printing stays linear in the size of the model.
 */
final class LayoutPrinter {

  /** Lines longer than this are broken where the layout allows. */
  static final int WIDTH = 80;

  private final Appendable out;
  private final String indentUnit;
  private int column;

  LayoutPrinter(Appendable out, int indent) {
    this.out = out;
    this.indentUnit = " ".repeat(Math.max(0, indent));
  }

  LayoutPrinter raw(String text) {
    try {
      out.append(text);
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
    column += text.length();
    return this;
  }

  /** Ends the line and indents the next one to {@code level}. */
  LayoutPrinter newline(int level) {
    raw("\n");
    column = 0;
    for (int i = 0; i < level; i++) {
      raw(indentUnit);
    }
    return this;
  }

  void print(Sx sx, int level) {
    if (sx instanceof Sx.Text t) {
      raw(t.text());
    } else if (sx instanceof Sx.Pair p) {
      raw(p.key()).raw(" ");
      print(p.value(), level);
    } else {
      Sx.Node n = (Sx.Node) sx;
      if (!n.forceBreak() && width(n, WIDTH - column) <= WIDTH - column) {
        printFlat(n);
      } else {
        printBroken(n, level);
      }
    }
  }

  private void printBroken(Sx.Node n, int level) {
    List<Sx> items = n.items();
    raw("(");
    for (int i = 0; i < items.size(); i++) {
      if (i < n.keep()) {
        if (i > 0) {
          raw(" ");
        }
        print(items.get(i), level);
      } else {
        newline(level + 1);
        print(items.get(i), level + 1);
      }
    }
    raw(")");
  }

  private void printFlat(Sx sx) {
    if (sx instanceof Sx.Text t) {
      raw(t.text());
    } else if (sx instanceof Sx.Pair p) {
      raw(p.key()).raw(" ");
      printFlat(p.value());
    } else {
      raw("(");
      List<Sx> items = ((Sx.Node) sx).items();
      for (int i = 0; i < items.size(); i++) {
        if (i > 0) {
          raw(" ");
        }
        printFlat(items.get(i));
      }
      raw(")");
    }
  }

  /** The one-line width of {@code sx}, or any number above {@code budget} once it is known not to fit. */
  static int width(Sx sx, int budget) {
    if (sx instanceof Sx.Text t) {
      return t.text().length();
    }
    if (sx instanceof Sx.Pair p) {
      return p.key().length() + 1 + width(p.value(), budget - p.key().length() - 1);
    }
    Sx.Node n = (Sx.Node) sx;
    if (n.forceBreak()) {
      return budget + 1;
    }
    int total = 2 + Math.max(0, n.items().size() - 1);
    for (Sx item : n.items()) {
      if (total > budget) {
        return total;
      }
      total += width(item, budget - total);
    }
    return total;
  }
}
