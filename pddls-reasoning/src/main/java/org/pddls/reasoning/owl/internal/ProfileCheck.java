package org.pddls.reasoning.owl.internal;

import java.util.List;
import java.util.stream.Collectors;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.SourceSpan;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.KnowledgeSource;
import org.semanticweb.owlapi.model.OWLOntology;
import org.semanticweb.owlapi.profiles.OWL2DLProfile;
import org.semanticweb.owlapi.profiles.OWLProfileViolation;

/**
 * Warns when the knowledge is outside OWL 2 DL (HermiT then reasons over what it can, and its answers may
 * be incomplete): one warning with the count, then the first few violations.
 */
final class ProfileCheck {
  private ProfileCheck() {}

  /** The files the merged knowledge came from: the profile is checked on their union, not file by file. */
  static String label(KnowledgeBase kb) {
    String files = kb.sources().stream().map(KnowledgeSource::name).collect(Collectors.joining(", "));
    return files.isEmpty() ? "knowledge" : files;
  }

  static void warn(OWLOntology ontology, String where, int max, ErrorHandler handler) {
    SourceSpan span = new SourceSpan(where, 0, 0, 0, 0);
    List<OWLProfileViolation> violations = new OWL2DLProfile().checkOntology(ontology).getViolations();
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
              "  " + v.getClass().getSimpleName() + ": " + String.valueOf(v).replaceAll("\\s+", " ").strip(), ""));
    }
  }
}
