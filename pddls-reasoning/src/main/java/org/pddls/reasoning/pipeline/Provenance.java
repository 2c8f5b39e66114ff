package org.pddls.reasoning.pipeline;

import java.util.List;
import java.util.Objects;

/** Where a triple of a {@link PipelineResult} came from: the first way it entered the graph. */
public sealed interface Provenance {

  /** One line for people: {@code asserted in a.ttl, b.ttl}, {@code inferred by HermiT (round 1)}, ... */
  String describe();

  /** Stated by the caller's sources, in the order given. */
  record Asserted(List<String> sources) implements Provenance {
    public Asserted {
      sources = List.copyOf(sources);
    }

    @Override
    public String describe() {
      return "asserted in " + String.join(", ", sources);
    }
  }

  /**
   * Inferred by the OWL reasoner.
   *
   * @param round 0 for the first materialization (before any conditional predicate), r for the one after CP
   *     round r
   */
  record Inferred(String reasoner, int round) implements Provenance {
    public Inferred {
      Objects.requireNonNull(reasoner, "reasoner");
    }

    @Override
    public String describe() {
      return "inferred by " + reasoner + (round == 0 ? "" : " after conditional predicates round " + round);
    }
  }

  /**
   * Established by a conditional predicate's rule.
   *
   * @param rule the rule's id: the shape IRI, or {@code <predicate> sparql #n} for a SPARQL literal
   * @param round the CP round, from 1
   */
  record Established(String predicate, String rule, int round) implements Provenance {
    public Established {
      Objects.requireNonNull(predicate, "predicate");
      Objects.requireNonNull(rule, "rule");
    }

    @Override
    public String describe() {
      return "established for <" + predicate + "> by " + rule + " (round " + round + ")";
    }
  }
}
