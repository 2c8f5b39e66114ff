package org.pddls.core.check.internal;

import java.util.HashSet;
import java.util.Set;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.DiagnosticCollector;
import org.pddls.core.model.SourceSpan;

/**
 * Reports findings of one check pass. Knows the one policy decision of the checker: a benchmark quirk is a
 * warning by default and an error in strict mode. A missing requirement is reported once per document, at
 * its first use, rather than at every use.
 */
final class Findings {

  private final DiagnosticCollector collector;
  private final boolean strict;
  private final Set<String> missingRequirementsReported = new HashSet<>();

  Findings(DiagnosticCollector collector, boolean strict) {
    this.collector = collector;
    this.strict = strict;
  }

  void error(SourceSpan span, String code, String message, String hint) {
    collector.report(Diagnostic.error(span, code, message, hint));
  }

  void warning(SourceSpan span, String code, String message, String hint) {
    collector.report(Diagnostic.warning(span, code, message, hint));
  }

  /** A well-known quirk of published benchmarks: accepted with a warning unless strict. */
  void quirk(SourceSpan span, String code, String message, String hint) {
    if (strict) {
      error(span, code, message, hint);
    } else {
      warning(span, code, message, hint);
    }
  }

  /**
   * {@code feature} was used without {@code requirement}. Always a quirk: planners ignore
   * {@code :requirements}, and published benchmarks leave out more than {@code :typing},
   * {@code :equality} and {@code :fluents} (IPC 2004's promela domains use derived predicates, quantifiers,
   * {@code or} and {@code not} declaring only {@code :equality :typing}).
   */
  void missingRequirement(SourceSpan span, String requirement, String feature) {
    if (missingRequirementsReported.add(requirement)) {
      quirk(
          span,
          "missing-requirement",
          feature + " used without requirement " + requirement,
          "add " + requirement + " to :requirements");
    }
  }

  void throwIfErrors() {
    collector.throwIfErrors();
  }
}
