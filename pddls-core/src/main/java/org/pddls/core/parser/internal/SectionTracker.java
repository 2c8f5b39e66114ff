package org.pddls.core.parser.internal;

import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.pddls.core.model.SourceSpan;

/**
 * Remembers which sections (or action parts) of one construct were seen, and where: a second one of a kind
 * is an error, one out of the order of the BNF is a quirk (warning, or error when strict). The model does
 * not keep the order, so this is the only place it is checked.
 */
final class SectionTracker {

  private final Builders b;
  private final String owner;
  private final List<String> order;
  private final Map<String, SourceSpan> seen = new HashMap<>();
  private int highestRank = -1;
  private String highest;

  /**
   * @param owner how messages name the construct: "domain", "action 'move'"
   * @param order the keywords in BNF order; a keyword not listed may appear anywhere
   */
  SectionTracker(Builders b, String owner, List<String> order) {
    this.b = b;
    this.owner = owner;
    this.order = order;
  }

  /** Returns false for a duplicate, which the caller then ignores. */
  boolean enter(String written, SourceSpan span, boolean repeatable) {
    String keyword = written.toLowerCase(Locale.ROOT);
    SourceSpan first = seen.putIfAbsent(keyword, span);
    if (first != null && !repeatable) {
      b.error(
          span,
          "duplicate-section",
          "duplicate " + keyword + " section in the " + owner,
          "the first one is at " + first.line() + ":" + first.column() + "; merge the two");
      return false;
    }
    int rank = order.indexOf(keyword);
    if (rank < 0) {
      return true;
    }
    if (rank < highestRank) {
      b.quirk(
          span,
          "section-order",
          keyword + " after " + highest + " in the " + owner,
          "PDDL orders them " + String.join(", ", order) + "; move " + keyword + " before " + highest);
    } else {
      highestRank = rank;
      highest = keyword;
    }
    return true;
  }

  boolean has(String keyword) {
    return seen.containsKey(keyword);
  }
}
