package org.pddls.planner.validate.internal;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.pddls.core.model.PddlNames;

/**
 * Interns the names of one kind (objects, predicates or functions) as dense ids. PDDL names are
 * case-insensitive, so ids are keyed by {@link PddlNames#key}; the first spelling seen is kept for
 * messages, so a report speaks the domain's words.
 */
final class NameIds {
  private final Map<String, Integer> ids = new HashMap<>();
  private final List<String> spellings = new ArrayList<>();

  int intern(String name) {
    return ids.computeIfAbsent(PddlNames.key(name), k -> {
      spellings.add(name);
      return spellings.size() - 1;
    });
  }

  /** The id of {@code name}, or -1 when it was never interned. */
  int find(String name) {
    Integer id = ids.get(PddlNames.key(name));
    return id == null ? -1 : id;
  }

  String spelling(int id) {
    return spellings.get(id);
  }

  int size() {
    return spellings.size();
  }
}
