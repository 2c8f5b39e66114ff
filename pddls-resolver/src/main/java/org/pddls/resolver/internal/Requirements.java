package org.pddls.resolver.internal;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.pddls.core.model.Domain;
import org.pddls.core.model.PddlNames;

/**
 * The output domain's requirements: the union of the merged domains' (lower case, first-seen order) without
 * {@code :semantics}, plus {@code :typing} when types are declared and no requirement implies it, so that a
 * merge of a typed and an untyped vendor domain stays valid, and {@code :numeric-fluents} /
 * {@code :object-fluents} when functions are declared without them (IBM's demo2 uses numeric fluents
 * under {@code :strips :adl :typing}; strict checkers and planners want them declared).
 */
final class Requirements {
  private Requirements() {}

  static Domain adjust(Domain d) {
    List<String> r = new ArrayList<>();
    for (String q : d.requirements()) {
      String k = q.toLowerCase(Locale.ROOT);
      if (!k.equals(":semantics") && !r.contains(k)) {
        r.add(k);
      }
    }
    if (!d.types().isEmpty() && !r.contains(":typing") && !r.contains(":adl")) {
      r.add(":typing");
    }
    boolean fluents = r.contains(":fluents");
    boolean numeric = d.functions().stream()
        .anyMatch(f -> f.isNumeric() && !(r.contains(":action-costs") && PddlNames.same(f.name(), "total-cost")));
    if (numeric && !fluents && !r.contains(":numeric-fluents")) {
      r.add(":numeric-fluents");
    }
    boolean objectFluents = d.functions().stream().anyMatch(f -> !f.isNumeric());
    if (objectFluents && !fluents && !r.contains(":object-fluents")) {
      r.add(":object-fluents");
    }
    return d.toBuilder().context(null).requirements(r).build();
  }
}
