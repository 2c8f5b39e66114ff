package org.pddls.reasoning.pipeline.internal;

import org.pddls.reasoning.pipeline.Provenance;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Triple;
import org.apache.jena.sparql.graph.GraphReadOnly;
import org.pddls.core.diag.Diagnostic;
import org.pddls.reasoning.cp.EstablishedFact;

/**
 * What the pipeline gave: the whole graph (read-only), the triples it added in the order it added them, a
 * {@link Provenance} for every triple of the graph, the established facts (also the 0-ary and n-ary ones,
 * which have no triple), and how the iteration ended. Immutable.
 */
public final class PipelineResult {

  private final Graph graph;
  private final Set<Triple> added;
  private final Map<Triple, Provenance> provenance;
  private final List<EstablishedFact> facts;
  private final int rounds;
  private final boolean fixpoint;
  private final List<Diagnostic> warnings;

  /**
   * For the pipeline's implementation; the collections are copied. (The pipeline's own run hands its
   * collections over without copies, through {@link #adopt}: at the scaled pegs and holes, N = 1000, copying
   * the 188,000-triple ledger and the added set cost a tenth of the resolution.)
   */
  public PipelineResult(
      Graph graph,
      Set<Triple> added,
      Map<Triple, Provenance> provenance,
      List<EstablishedFact> facts,
      int rounds,
      boolean fixpoint,
      List<Diagnostic> warnings) {
    this(graph, new LinkedHashSet<>(added), new LinkedHashMap<>(provenance), List.copyOf(facts), rounds, fixpoint,
        warnings, true);
  }

  private PipelineResult(Graph graph, Set<Triple> added, Map<Triple, Provenance> provenance,
      List<EstablishedFact> facts, int rounds, boolean fixpoint, List<Diagnostic> warnings, boolean wrapOnly) {
    this.graph = new GraphReadOnly(graph);
    this.added = Collections.unmodifiableSet(added);
    this.provenance = Collections.unmodifiableMap(provenance);
    this.facts = Collections.unmodifiableList(facts);
    this.rounds = rounds;
    this.fixpoint = fixpoint;
    this.warnings = List.copyOf(warnings);
  }

  /**
   * For the pipeline's implementation: a result over collections that the caller hands over and never
   * changes again (they are wrapped, not copied).
   */
  public static PipelineResult adopt(Graph graph, Set<Triple> added, Map<Triple, Provenance> provenance,
      List<EstablishedFact> facts, int rounds, boolean fixpoint, List<Diagnostic> warnings) {
    return new PipelineResult(graph, added, provenance, facts, rounds, fixpoint, warnings, true);
  }

  /** Asserted, inferred and established triples together; read-only. */
  public Graph graph() {
    return graph;
  }

  /** The triples the pipeline added (inferred by OWL or established by a rule), in order of addition. */
  public Set<Triple> added() {
    return added;
  }

  /** Where {@code triple} came from, if it is in the graph. */
  public Optional<Provenance> provenanceOf(Triple triple) {
    return Optional.ofNullable(provenance.get(triple));
  }

  /** The provenance of every triple of the graph. */
  public Map<Triple, Provenance> provenance() {
    return provenance;
  }

  /** The added triples that a conditional predicate established (not those OWL inferred from them). */
  public List<Triple> established() {
    return added.stream().filter(t -> provenance.get(t) instanceof Provenance.Established).toList();
  }

  /** Every fact the rules established, in the order found. */
  public List<EstablishedFact> facts() {
    return facts;
  }

  /** CP rounds run (1 for the paper's equation). */
  public int rounds() {
    return rounds;
  }

  /** True when the last CP round established nothing new. */
  public boolean fixpoint() {
    return fixpoint;
  }

  public List<Diagnostic> warnings() {
    return warnings;
  }
}
