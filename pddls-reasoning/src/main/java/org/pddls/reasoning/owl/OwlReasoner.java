package org.pddls.reasoning.owl;

import java.util.Objects;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.owl.internal.WarmReasoner;
import org.pddls.reasoning.owl.internal.structural.StructuralInferences;

/**
 * HermiT (1.4.5.519) through the OWL API (5.5.1): {@code OwlReasoner.create(settings).prepare(kb, handler)}
 * bridges the knowledge base to the OWL API once, checks the OWL 2 DL profile (warnings), checks
 * consistency, classifies the TBox and realizes the ABox, and returns warm {@link OwlInferences}.
 *
 * <p>Knowledge in the structural fragment (class assertions, named subclass edges, declarations, property
 * assertions, annotations, literals of the common datatypes: the package documentation lists it) is answered
 * without the OWL API and HermiT, by a closure over its triples that gives what HermiT gives, warnings
 * included (none); a call whose extra facts leave the fragment is answered by HermiT, prepared then.
 * {@link ReasonerSettings#structural()} false always runs HermiT. {@link OwlInferences#timings()} names the
 * path: {@code structural}, or HermiT's steps.
 */
public final class OwlReasoner {

  private final ReasonerSettings settings;

  private OwlReasoner(ReasonerSettings settings) {
    this.settings = Objects.requireNonNull(settings, "settings");
  }

  public static OwlReasoner create(ReasonerSettings settings) {
    return new OwlReasoner(settings);
  }

  public static OwlReasoner create() {
    return new OwlReasoner(ReasonerSettings.DEFAULT);
  }

  public ReasonerSettings settings() {
    return settings;
  }

  /**
   * @param handler receives the warnings (outside OWL 2 DL)
   * @throws InconsistentKnowledgeException with a justification if the knowledge has no model
   * @throws ReasoningTimeoutException if a step takes longer than the timeout
   */
  public OwlInferences prepare(KnowledgeBase kb, ErrorHandler handler) {
    // On a deep stack: the profile check and the ontology's indexes recurse on nested class expressions.
    ErrorHandler h = handler == null ? ErrorHandler.silent() : handler;
    if (settings.structural()) {
      OwlInferences structural = StructuralInferences.prepare(kb, settings, () -> hermit(kb, h));
      if (structural != null) {
        return structural;
      }
    }
    return hermit(kb, h);
  }

  private OwlInferences hermit(KnowledgeBase kb, ErrorHandler h) {
    return org.pddls.reasoning.internal.DeepStack.call("OWL reasoning", "knowledge",
        () -> WarmReasoner.prepare(kb, settings, h));
  }

  public OwlInferences prepare(KnowledgeBase kb) {
    return prepare(kb, ErrorHandler.silent());
  }
}
