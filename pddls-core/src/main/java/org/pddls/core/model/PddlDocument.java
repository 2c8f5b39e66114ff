package org.pddls.core.model;

import java.util.List;

/** What one PDDL file defines: a domain or a problem. */
public sealed interface PddlDocument permits Domain, Problem {
  String name();

  List<String> requirements();

  /** The {@code :context} section, or {@code null} for plain PDDL. */
  Context context();

  SourceSpan span();
}
