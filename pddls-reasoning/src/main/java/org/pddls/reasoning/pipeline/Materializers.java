package org.pddls.reasoning.pipeline;

import org.apache.jena.reasoner.ReasonerRegistry;
import org.pddls.reasoning.pipeline.internal.JenaRuleMaterializer;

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

  /** Jena's OWL micro rule reasoner (RDFS plus inverse, symmetric, transitive, equivalent properties and classes). */
  public static Materializer jenaOwlMicro() {
    return new JenaRuleMaterializer(ReasonerRegistry.getOWLMicroReasoner(), "Jena OWL micro");
  }

  /** Jena's RDFS rule reasoner. */
  public static Materializer jenaRdfs() {
    return new JenaRuleMaterializer(ReasonerRegistry.getRDFSReasoner(), "Jena RDFS");
  }
}
