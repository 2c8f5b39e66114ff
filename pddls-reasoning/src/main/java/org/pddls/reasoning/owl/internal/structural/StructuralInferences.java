package org.pddls.reasoning.owl.internal.structural;

import java.time.Duration;
import java.util.Collection;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.function.Supplier;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.Triple;
import org.apache.jena.sparql.graph.GraphReadOnly;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.owl.Entailment;
import org.pddls.reasoning.owl.OwlInferences;
import org.pddls.reasoning.owl.ReasonerSettings;
import org.pddls.reasoning.owl.internal.InertFacts;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * {@link OwlInferences} of a knowledge base inside the structural fragment ({@link FragmentScan}), computed
 * as a closure over its triples: no OWL API, no HermiT. A call whose extra facts leave the fragment, and an
 * entailment question about built-in vocabulary, goes to HermiT, prepared on first such need (the supplier);
 * every other answer equals HermiT's (the equivalence suite {@code StructuralEquivalenceTest} compares them).
 */
public final class StructuralInferences implements OwlInferences {

  private static final Logger LOG = LoggerFactory.getLogger(StructuralInferences.class);

  private final KnowledgeBase kb;
  private final ReasonerSettings settings;
  private final Signature sig;
  private final ClassClosure closure;
  private final InertFacts inert;
  private final Supplier<OwlInferences> hermitFactory;
  private final Map<String, Duration> timings = new LinkedHashMap<>();
  private OwlInferences hermit;
  private Graph baseInferred;

  private StructuralInferences(KnowledgeBase kb, ReasonerSettings settings, Signature sig,
      Supplier<OwlInferences> hermitFactory, Duration scan) {
    this.kb = kb;
    this.settings = settings;
    this.sig = sig;
    this.closure = new ClassClosure(sig.supers);
    this.inert = new InertFacts(sig.mentioned, sig.individualIris());
    this.hermitFactory = hermitFactory;
    timings.put("structural", scan);
  }

  /**
   * The structural inferences of {@code kb}, or null when it lies outside the fragment (then HermiT must
   * reason about it). {@code hermit} prepares HermiT over the same knowledge, for the calls that need it.
   */
  public static StructuralInferences prepare(KnowledgeBase kb, ReasonerSettings settings,
      Supplier<OwlInferences> hermit) {
    long start = System.nanoTime();
    FragmentScan.Outcome scan = FragmentScan.of(kb.graph());
    Duration took = Duration.ofNanos(System.nanoTime() - start);
    if (!scan.inside()) {
      LOG.debug("OWL reasoning by HermiT: the knowledge is outside the structural fragment ({})", scan.outside());
      return null;
    }
    LOG.debug("OWL reasoning by the structural closure (no HermiT): {} triples, {} terms, scanned in {} ms",
        kb.graph().size(), scan.signature().kinds.size(), took.toMillis());
    return new StructuralInferences(kb, settings, scan.signature(), hermit, took);
  }

  @Override
  public synchronized Graph inferred() {
    if (baseInferred == null) {
      baseInferred = new GraphReadOnly(ClosureGraph.of(sig, closure, settings, null, kb.graph(), null));
    }
    return baseInferred;
  }

  @Override
  public synchronized Graph infer(Graph extraAssertions, Collection<String> individualIris,
      Collection<String> propertyIris) {
    Signature s = withExtra(extraAssertions, "infer");
    if (s == null) {
      return hermit().infer(extraAssertions, individualIris, propertyIris);
    }
    return ClosureGraph.of(s, closureOf(s), settings, individualIris, kb.graph(), extraAssertions);
  }

  @Override
  public synchronized Graph materialize(Graph data) {
    return materialize(data, null, null);
  }

  @Override
  public synchronized Graph materialize(Graph data, Collection<String> individualIris,
      Collection<String> propertyIris) {
    long start = System.nanoTime();
    Signature s = withExtra(data, "materialize");
    if (s == null) {
      return hermit().materialize(data, individualIris, propertyIris);
    }
    Graph out = ClosureGraph.of(s, closureOf(s), settings, individualIris, kb.graph(), data);
    LOG.debug("structural materialization: {} triples in, {} inferred, in {} ms", data.size(), out.size(),
        (System.nanoTime() - start) / 1_000_000);
    return out;
  }

  @Override
  public boolean inert(Graph data, Collection<Triple> facts) {
    return inert.allInert(data, facts, kb.graph());
  }

  @Override
  public synchronized Entailment entailment(Graph extraAssertions, Triple fact) {
    for (Node n : new Node[] {fact.getSubject(), fact.getPredicate(), fact.getObject()}) {
      if (!n.isURI()) {
        throw new IllegalArgumentException("not an IRI: " + n);
      }
    }
    Signature s = withExtra(extraAssertions, "entailment");
    Entailment answer = s == null ? null : FactAnswer.of(s, closureOf(s), fact, kb.graph(), extraAssertions);
    if (answer == null) {
      LOG.debug("entailment of {} goes to HermiT", fact);
      return hermit().entailment(extraAssertions, fact);
    }
    return answer;
  }

  @Override
  public synchronized Map<String, Duration> timings() {
    Map<String, Duration> out = new LinkedHashMap<>(timings);
    if (hermit != null) {
      out.putAll(hermit.timings());
    }
    return Collections.unmodifiableMap(out);
  }

  /** The signature with {@code extra}, or null when the extra facts leave the fragment. */
  private Signature withExtra(Graph extra, String call) {
    if (extra == null || extra.isEmpty()) {
      return sig;
    }
    FragmentScan.Outcome o = FragmentScan.extend(sig, extra, kb.graph());
    if (!o.inside()) {
      LOG.debug("{}: the extra facts leave the structural fragment ({}); HermiT answers", call, o.outside());
      return null;
    }
    return o.signature();
  }

  private ClassClosure closureOf(Signature s) {
    return s == sig ? closure : new ClassClosure(s.supers);
  }

  private OwlInferences hermit() {
    if (hermit == null) {
      long start = System.nanoTime();
      hermit = hermitFactory.get();
      LOG.debug("HermiT prepared on demand in {} ms", (System.nanoTime() - start) / 1_000_000);
    }
    return hermit;
  }
}
