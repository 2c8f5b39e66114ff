package org.pddls.planner.validate.internal;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * Interns the names of one kind (objects, predicates or functions) as dense ids. PDDL names are
 * case-insensitive, so ids are keyed by the lower-cased name; the first spelling seen is kept for
 * messages, so a report speaks the domain's words.
 */
final class Names {
  private final Map<String, Integer> ids = new HashMap<>();
  private final List<String> spellings = new ArrayList<>();

  static String key(String name) {
    return name.toLowerCase(Locale.ROOT);
  }

  int intern(String name) {
    return ids.computeIfAbsent(key(name), k -> {
      spellings.add(name);
      return spellings.size() - 1;
    });
  }

  /** The id of {@code name}, or -1 when it was never interned. */
  int find(String name) {
    Integer id = ids.get(key(name));
    return id == null ? -1 : id;
  }

  String spelling(int id) {
    return spellings.get(id);
  }

  int size() {
    return spellings.size();
  }
}
