package org.pddls.reasoning.pipeline.internal;

import java.util.ArrayList;
import java.util.Collection;
import java.util.LinkedHashMap;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Triple;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.reasoning.cp.ConditionalPredicates;
import org.pddls.reasoning.cp.ConditionalRule;
import org.pddls.reasoning.cp.CpResult;
import org.pddls.reasoning.cp.RuleSites;
import org.pddls.reasoning.cp.EstablishedFact;
import org.pddls.reasoning.cp.PredicateSignature;
import org.pddls.reasoning.cp.internal.StageDiagnostics;
import org.pddls.reasoning.kb.internal.Graphs;
import org.pddls.reasoning.pipeline.PipelineSettings;
import org.pddls.reasoning.pipeline.Provenance;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/** One run of OWL → CP → OWL (→ CP → OWL ...): a working graph and its provenance ledger. */
public final class PipelineRun {

  private static final Logger LOG = LoggerFactory.getLogger(PipelineRun.class);

  private final Materializer materializer;
  private final PipelineSettings settings;
  private final StageDiagnostics reporter;
  // Not Jena 5's default GraphMem2Fast: its linear-probing triple sets take the raw Triple.hashCode
  // (s>>1 ^ p ^ o<<1), which for sequentially numbered IRIs gives few distinct values, so adding many
  // established facts between numbered individuals degrades to linear probing over long runs. See Graphs.
  private final Graph graph = Graphs.newGraph();
  // Holds every triple of the graph, so it answers "already there?" without asking the graph.
  private final Map<Triple, Provenance> provenance = new TripleLedger();
  // The established triples, apart (see EstablishedGraph); rules, reasoner and result read both through view.
  private final EstablishedGraph established =
      new EstablishedGraph(t -> provenance.get(t) instanceof Provenance.Established);
  private final Graph view = new DisjointUnion(graph, established);
  // The triples added, in order; no duplicates since add() checks the ledger first. (A list, not a second
  // hash set of the 177,665 established triples: the result sees it as a set through AddedTriples.)
  private final List<Triple> added = new ArrayList<>();
  // Where the rules are written, for their diagnostics.
  private RuleSites ruleSites = RuleSites.NONE;
  // How many of the added triples the materializer has seen (those before its last call).
  private int seenByMaterializer;

  public PipelineRun(Materializer materializer, PipelineSettings settings, ErrorHandler handler) {
    this.materializer = materializer;
    this.settings = settings;
    this.reporter = new StageDiagnostics(handler);
  }

  public PipelineResult run(List<AssertedGraph> sources, Collection<PredicateSignature> signatures) {
    assertSources(sources);
    materialize(0);
    ConditionalPredicates cp = ConditionalPredicates.create(settings.cp());
    // The facts of all rounds, in order found; the set to find those already known is only built for a
    // second round (a round's own facts are distinct already, see CpResult).
    List<EstablishedFact> facts = new ArrayList<>();
    Set<EstablishedFact> known = null;
    int maxRounds = settings.untilFixpoint() ? settings.maxRounds() : 1;
    int round = 0;
    boolean fixpoint = false;
    while (round < maxRounds) {
      round++;
      long start = System.nanoTime();
      int roundNow = round;
      // One provenance per rule and round, shared by its facts (a rule establishes its own predicate only).
      Map<ConditionalRule, Provenance> provenances = new HashMap<>();
      CpResult result = cp.evaluate(view, signatures, reporter, ruleSites);
      long evaluated = System.nanoTime();
      int newFacts = 0;
      int newTriples = 0;
      if (round > 1 && known == null) {
        known = new HashSet<>(facts);
      }
      for (EstablishedFact fact : result.facts()) {
        if (known == null || known.add(fact)) {
          facts.add(fact);
          newFacts++;
        }
        Optional<Triple> triple = fact.toTriple();
        if (triple.isPresent() && add(triple.get(), provenances.computeIfAbsent(fact.rule(),
            r -> new Provenance.Established(fact.predicate(), r.id(), roundNow)))) {
          newTriples++;
        }
      }
      LOG.debug("CP round {}: {} new facts, {} new triples (rules {} ms, adding {} ms)", round, newFacts,
          newTriples, millis(start, evaluated), millis(evaluated, System.nanoTime()));
      if (newFacts == 0 && newTriples == 0) {
        fixpoint = true;
        break;
      }
      materialize(round);
    }
    if (settings.untilFixpoint() && !fixpoint) {
      reporter.warning("cp-no-fixpoint",
          "conditional predicates still established new facts after " + maxRounds + " rounds: stopped",
          "check for rules that create new nodes (IRI(...), BNODE(), blank nodes in a CONSTRUCT)");
    }
    return PipelineResult.adopt(
        view, new AddedTriples(added, provenance), provenance, facts, round, fixpoint, reporter.warnings());
  }

  private void assertSources(List<AssertedGraph> sources) {
    Map<Triple, List<String>> bySource = new LinkedHashMap<>();
    ruleSites = new DocumentRuleSites(sources);
    for (AssertedGraph source : sources) {
      source.graph().find().forEach(t -> {
        List<String> names = bySource.computeIfAbsent(t, k -> new ArrayList<>(1));
        if (!names.contains(source.name())) {
          names.add(source.name());
        }
      });
      graph.getPrefixMapping().setNsPrefixes(source.graph().getPrefixMapping());
    }
    bySource.forEach((t, names) -> {
      graph.add(t);
      provenance.put(t, new Provenance.Asserted(names));
    });
  }

  private void materialize(int round) {
    long start = System.nanoTime();
    List<Triple> since = added.subList(seenByMaterializer, added.size());
    if (round > 0 && !materializer.mayInferMore(view, since)) {
      // At the scaled pegs and holes (N = 1000): 177,665 insertable facts that no axiom mentions, 0.6 s saved.
      LOG.debug("{} round {}: skipped, the {} triples added since its last call cannot change what it infers ({} ms)",
          materializer.name(), round, since.size(), millis(start, System.nanoTime()));
      seenByMaterializer = added.size();
      return;
    }
    Graph inferred = materializer.infer(view);
    long inferredAt = System.nanoTime();
    // Copy first: the inferred graph may be a view over the working graph.
    List<Triple> triples = inferred.find().toList();
    Provenance p = new Provenance.Inferred(materializer.name(), round);
    int n = 0;
    for (Triple t : triples) {
      if (add(t, p)) {
        n++;
      }
    }
    seenByMaterializer = added.size();
    LOG.debug("{} round {}: {} new triples (inference {} ms, adding {} ms)", materializer.name(), round, n,
        millis(start, inferredAt), millis(inferredAt, System.nanoTime()));
  }

  private static long millis(long from, long to) {
    return (to - from) / 1_000_000;
  }

  private boolean add(Triple t, Provenance p) {
    if (provenance.putIfAbsent(t, p) != null) {
      return false;
    }
    if (p instanceof Provenance.Established) {
      established.enter(t);
    } else {
      graph.add(t);
    }
    added.add(t);
    return true;
  }
}
