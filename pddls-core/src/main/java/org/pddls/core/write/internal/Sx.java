package org.pddls.core.write.internal;

import java.util.List;
import java.util.function.Supplier;

/**
 * The layout tree the writer prints: what goes on one line if it fits and how it breaks if it does not. The
 * model is turned into this small vocabulary once, so that the width rule lives in one place
 * ({@link LayoutPrinter}) instead of in every construct.
 */
sealed interface Sx permits Sx.Text, Sx.Node, Sx.Pair, Sx.Lazy {

  /** Keeps every item of a node on its first line: atoms, parameter lists. */
  int NEVER_BREAK = Integer.MAX_VALUE;

  /** A token or a fixed piece of text without line breaks. */
  record Text(String text) implements Sx {}

  /**
   * {@code (item1 item2 ...)}. Broken, the first {@code keep} items stay on the opening line and each other
   * item goes on a line of its own, one level deeper; {@code forceBreak} breaks it even when it fits.
   */
  record Node(List<Sx> items, int keep, boolean forceBreak) implements Sx {
    public Node {
      items = List.copyOf(items);
    }
  }

  /** {@code :key value} of an action body: the value starts on the key's line and breaks below it. */
  record Pair(String key, Sx value) implements Sx {}

  /**
   * A subtree laid out when it is printed or measured: nested formulas are expanded one level at a time, so
   * that no walk over the layout recurses as deep as the formula is nested.
   */
  record Lazy(Supplier<Sx> layout) implements Sx {
    Sx expand() {
      Sx sx = layout.get();
      while (sx instanceof Lazy l) {
        sx = l.layout.get();
      }
      return sx;
    }
  }

  static Sx lazy(Supplier<Sx> layout) {
    return new Lazy(layout);
  }

  static Sx text(String text) {
    return new Text(text);
  }

  static Sx node(int keep, List<Sx> items) {
    return new Node(items, keep, false);
  }

  static Sx node(int keep, Sx... items) {
    return new Node(List.of(items), keep, false);
  }

  static Sx broken(int keep, List<Sx> items) {
    return new Node(items, keep, true);
  }
}
