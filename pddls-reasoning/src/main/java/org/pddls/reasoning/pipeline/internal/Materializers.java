package org.pddls.reasoning.pipeline.internal;

import java.util.Objects;
import org.apache.jena.reasoner.ReasonerRegistry;
import org.pddls.reasoning.owl.OwlInferences;

/**
 * Ready-made {@link Materializer}s. The Jena ones are light-weight forward/backward rule reasoners, not
 * OWL 2 DL: they cover what the conditional-predicate pipeline most needs to propagate (sub-classes and
 * sub-properties, domains and ranges, inverse, symmetric and transitive properties, equivalences) and are
 * meant for tests and small knowledge bases; plug in HermiT for OWL 2 DL.
 */
public final class Materializers {

  private Materializers() {}

  /** Infers nothing: the pipeline is then CP alone. */
  public static Materializer none() {
    return new Materializer() {
      @Override
      public org.apache.jena.graph.Graph infer(org.apache.jena.graph.Graph data) {
        return org.apache.jena.graph.Graph.emptyGraph;
      }

      @Override
      public String name() {
        return "no reasoner";
      }
    };
  }

  /**
   * HermiT, warm: {@code OwlInferences.materialize} of a knowledge base prepared once. The pipeline's data
   * then holds the knowledge base's triples (ignored by HermiT, which has them already) plus whatever else
   * the run added (problem facts, established facts, earlier inferences), so OWL → CP → OWL is the paper's
   * equation with OWL 2 DL. Run the pipeline over the same knowledge base (see {@link
   * ReasoningPipeline#run(org.pddls.reasoning.kb.KnowledgeBase, java.util.List, java.util.Collection,
   * org.pddls.core.diag.ErrorHandler)}).
   */
  public static Materializer hermit(OwlInferences owl) {
    Objects.requireNonNull(owl, "owl");
    return new Materializer() {
      @Override
      public org.apache.jena.graph.Graph infer(org.apache.jena.graph.Graph data) {
        return owl.materialize(data);
      }

      @Override
      public boolean mayInferMore(org.apache.jena.graph.Graph data,
          java.util.Collection<org.apache.jena.graph.Triple> added) {
        return !owl.inert(data, added);
      }

      @Override
      public String name() {
        return HERMIT;
      }
    };
  }

  /**
   * {@link #hermit(OwlInferences)} restricted to what a caller asks about: inferences about {@code
   * individualIris} only and object property assertions of {@code propertyIris} only (null: all of them);
   * the property assertions among a few individuals are then decided pair by pair, never by enumerating a
   * property over the whole ABox. Conditional predicates evaluated in between see the asserted triples plus
   * these inferences only: a rule that needs inferences about other individuals or properties establishes
   * less.
   */
  public static Materializer hermit(OwlInferences owl, java.util.Collection<String> individualIris,
      java.util.Collection<String> propertyIris) {
    Objects.requireNonNull(owl, "owl");
    java.util.List<String> individuals = individualIris == null ? null : java.util.List.copyOf(individualIris);
    java.util.List<String> properties = propertyIris == null ? null : java.util.List.copyOf(propertyIris);
    return new Materializer() {
      @Override
      public org.apache.jena.graph.Graph infer(org.apache.jena.graph.Graph data) {
        return owl.materialize(data, individuals, properties);
      }

      @Override
      public boolean mayInferMore(org.apache.jena.graph.Graph data,
          java.util.Collection<org.apache.jena.graph.Triple> added) {
        return !owl.inert(data, added);
      }

      @Override
      public String name() {
        return HERMIT;
      }
    };
  }

  /** How provenance names HermiT: {@code inferred by OWL (HermiT)}. */
  public static final String HERMIT = "OWL (HermiT)";

  /** Jena's OWL micro rule reasoner (RDFS plus inverse, symmetric, transitive, equivalent properties and classes). */
  public static Materializer jenaOwlMicro() {
    return new JenaRuleMaterializer(ReasonerRegistry.getOWLMicroReasoner(), "Jena OWL micro");
  }

  /** Jena's RDFS rule reasoner. */
  public static Materializer jenaRdfs() {
    return new JenaRuleMaterializer(ReasonerRegistry.getRDFSReasoner(), "Jena RDFS");
  }
}
