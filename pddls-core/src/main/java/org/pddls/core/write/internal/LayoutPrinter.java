package org.pddls.core.write.internal;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.ArrayDeque;
import java.util.Deque;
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

  /**
   * Prints {@code sx} at indentation {@code level}. Iterative: the pending pieces are kept on a stack, so the
   * nesting depth of the tree costs heap, not call stack.
   */
  void print(Sx sx, int level) {
    Deque<Object> todo = new ArrayDeque<>();
    todo.push(new Placed(sx, level));
    while (!todo.isEmpty()) {
      Object next = todo.pop();
      if (next instanceof String text) {
        raw(text);
      } else if (next instanceof Integer newlineLevel) {
        newline(newlineLevel);
      } else {
        Placed placed = (Placed) next;
        place(placed.sx(), placed.level(), todo);
      }
    }
  }

  /** A subtree still to print and the level it is printed at. */
  private record Placed(Sx sx, int level) {}

  private void place(Sx sx, int level, Deque<Object> todo) {
    if (sx instanceof Sx.Lazy l) {
      todo.push(new Placed(l.expand(), level));
    } else if (sx instanceof Sx.Text t) {
      raw(t.text());
    } else if (sx instanceof Sx.Pair p) {
      raw(p.key()).raw(" ");
      todo.push(new Placed(p.value(), level));
    } else {
      Sx.Node n = (Sx.Node) sx;
      if (!n.forceBreak() && width(n, WIDTH - column) <= WIDTH - column) {
        StringBuilder flat = new StringBuilder();
        appendFlat(n, flat);
        raw(flat.toString());
      } else {
        pushBroken(n, level, todo);
      }
    }
  }

  /** Pushes the pieces of a broken node in reverse, so that they pop in order. */
  private static void pushBroken(Sx.Node n, int level, Deque<Object> todo) {
    List<Sx> items = n.items();
    todo.push(")");
    for (int i = items.size() - 1; i >= 0; i--) {
      if (i < n.keep()) {
        todo.push(new Placed(items.get(i), level));
        if (i > 0) {
          todo.push(" ");
        }
      } else {
        todo.push(new Placed(items.get(i), level + 1));
        todo.push(level + 1);
      }
    }
    todo.push("(");
  }

  /** One-line text of a tree, iteratively (a flat tree may still be deep: text of a whole formula). */
  static void appendFlat(Sx sx, StringBuilder sb) {
    Deque<Object> todo = new ArrayDeque<>();
    todo.push(sx);
    while (!todo.isEmpty()) {
      Object next = todo.pop();
      if (next instanceof String text) {
        sb.append(text);
      } else if (next instanceof Sx.Lazy l) {
        todo.push(l.expand());
      } else if (next instanceof Sx.Text t) {
        sb.append(t.text());
      } else if (next instanceof Sx.Pair p) {
        sb.append(p.key()).append(' ');
        todo.push(p.value());
      } else {
        List<Sx> items = ((Sx.Node) next).items();
        todo.push(")");
        for (int i = items.size() - 1; i >= 0; i--) {
          todo.push(items.get(i));
          if (i > 0) {
            todo.push(" ");
          }
        }
        todo.push("(");
      }
    }
  }

  /** The one-line width of {@code sx}, or any number above {@code budget} once it is known not to fit. */
  static int width(Sx sx, int budget) {
    if (sx instanceof Sx.Lazy l) {
      return budget < 0 ? budget + 1 : width(l.expand(), budget);
    }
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
