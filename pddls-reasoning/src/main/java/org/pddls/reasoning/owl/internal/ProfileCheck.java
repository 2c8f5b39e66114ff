package org.pddls.reasoning.owl.internal;

import java.util.Comparator;
import java.util.List;
import java.util.Set;
import java.util.stream.Collectors;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.SourceSpan;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.KnowledgeSource;
import org.semanticweb.owlapi.model.OWLOntology;
import org.semanticweb.owlapi.profiles.OWL2DLProfile;
import org.semanticweb.owlapi.profiles.OWLProfileViolation;
import org.semanticweb.owlapi.profiles.violations.UseOfUndeclaredAnnotationProperty;
import org.semanticweb.owlapi.profiles.violations.UseOfUndeclaredClass;
import org.semanticweb.owlapi.profiles.violations.UseOfUndeclaredDataProperty;
import org.semanticweb.owlapi.profiles.violations.UseOfUndeclaredDatatype;
import org.semanticweb.owlapi.profiles.violations.UseOfUndeclaredObjectProperty;

/**
 * Warns when the knowledge is outside OWL 2 DL (HermiT then reasons over what it can, and its answers may
 * be incomplete): one warning with the count, then the first few violations, sorted (the OWL API reports them
 * in hash order). Use of an undeclared entity is not a violation here: the use declares it.
 */
final class ProfileCheck {
  private ProfileCheck() {}

  /** The files the merged knowledge came from: the profile is checked on their union, not file by file. */
  static String label(KnowledgeBase kb) {
    String files = kb.sources().stream().map(KnowledgeSource::name).collect(Collectors.joining(", "));
    return files.isEmpty() ? "knowledge" : files;
  }

  private static final Set<Class<?>> IMPLICIT_DECLARATIONS = Set.of(
      UseOfUndeclaredClass.class, UseOfUndeclaredObjectProperty.class, UseOfUndeclaredDataProperty.class,
      UseOfUndeclaredAnnotationProperty.class, UseOfUndeclaredDatatype.class);

  private static String text(OWLProfileViolation v) {
    // Without the ontology's ID, an anonymous one's number changes from run to run.
    return String.valueOf(v).replaceAll("\\s+", " ").replaceAll(" in OntologyID\\([^)]*\\)", "").strip();
  }

  /**
   * What leaves OWL 2 DL, in a stable order. A class or property used (rdf:type, rdfs:subClassOf, a property
   * assertion) but never declared is declared by its use, as the OWL API's lax parsing and Protégé read
   * RDFS-style knowledge: only what really leaves OWL 2 DL is listed. Time in proportion to the ontology: a
   * {@link Watchdog} task.
   */
  static List<OWLProfileViolation> violations(OWLOntology ontology) {
    return new OWL2DLProfile().checkOntology(ontology).getViolations().stream()
        .filter(v -> !IMPLICIT_DECLARATIONS.contains(v.getClass()))
        .sorted(Comparator.comparing((OWLProfileViolation v) -> v.getClass().getSimpleName())
            .thenComparing(ProfileCheck::text))
        .toList();
  }

  /** The warnings of {@code violations}, on the caller's thread (the handler is the caller's). */
  static void report(List<OWLProfileViolation> violations, String where, int max, ErrorHandler handler) {
    SourceSpan span = new SourceSpan(where, 0, 0, 0, 0);
    if (violations.isEmpty()) {
      return;
    }
    handler.report(
        Diagnostic.warning(
            span,
            "owl2-dl-profile",
            "the knowledge is outside OWL 2 DL (" + violations.size() + " violation"
                + (violations.size() == 1 ? "" : "s") + "); reasoning may be incomplete",
            "declare every entity and keep to OWL 2 DL's restrictions"));
    for (OWLProfileViolation v : violations.subList(0, Math.min(max, violations.size()))) {
      handler.report(
          Diagnostic.warning(
              span, "owl2-dl-violation",
              "  " + v.getClass().getSimpleName() + ": " + text(v), ""));
    }
  }
}
