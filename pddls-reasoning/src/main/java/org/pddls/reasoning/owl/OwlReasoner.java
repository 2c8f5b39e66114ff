package org.pddls.reasoning.owl;

import java.util.Objects;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.owl.internal.WarmReasoner;

/**
 * HermiT (1.4.5.519) through the OWL API (5.5.1): {@code OwlReasoner.create(settings).prepare(kb, handler)}
 * bridges the knowledge base to the OWL API once, checks the OWL 2 DL profile (warnings), checks
 * consistency, classifies the TBox and realizes the ABox, and returns warm {@link OwlInferences}.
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
    return org.pddls.reasoning.internal.DeepStack.call("OWL reasoning", "knowledge",
        () -> WarmReasoner.prepare(kb, settings, h));
  }

  public OwlInferences prepare(KnowledgeBase kb) {
    return prepare(kb, ErrorHandler.silent());
  }
}
