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
import org.pddls.reasoning.owl.internal.TaskClock;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * {@link OwlInferences} of a knowledge base inside the structural fragment ({@link FragmentScan}), computed
 * as the closure of its rules over its facts: no OWL API, no HermiT. The knowledge's closure is computed once;
 * a call's extra facts are a layer over it. A call whose extra facts leave the fragment or meet what the
 * closure does not decide ({@link Beyond}: an inconsistency, an equality), and an entailment question about
 * built-in vocabulary, goes to HermiT, prepared on first such need (the supplier); every other answer equals
 * HermiT's (the equivalence suite {@code StructuralEquivalenceTest} compares them).
 */
public final class StructuralInferences implements OwlInferences {

  private static final Logger LOG = LoggerFactory.getLogger(StructuralInferences.class);

  private final KnowledgeBase kb;
  private final ReasonerSettings settings;
  private final Signature sig;
  private final Facts facts;
  private final InertFacts inert;
  private final Supplier<OwlInferences> hermitFactory;
  private final Map<String, Duration> timings = new LinkedHashMap<>();
  private OwlInferences hermit;
  private Hierarchies hierarchies;
  private Graph baseInferred;

  private StructuralInferences(KnowledgeBase kb, ReasonerSettings settings, Signature sig, Facts facts,
      Supplier<OwlInferences> hermitFactory, Duration scan) {
    this.kb = kb;
    this.settings = settings;
    this.sig = sig;
    this.facts = facts;
    this.inert = new InertFacts(sig.mentioned, sig.individualIris());
    this.hermitFactory = hermitFactory;
    timings.put("structural", scan);
  }

  /**
   * The structural inferences of {@code kb}, or null when it lies outside the fragment or its closure meets
   * what the fragment does not decide (then HermiT must reason about it). {@code hermit} prepares HermiT over
   * the same knowledge, for the calls that need it.
   */
  public static StructuralInferences prepare(KnowledgeBase kb, ReasonerSettings settings,
      Supplier<OwlInferences> hermit) {
    long start = System.nanoTime();
    FragmentScan.Outcome scan = FragmentScan.of(kb.graph());
    if (!scan.inside()) {
      LOG.debug("OWL reasoning by HermiT: the knowledge is outside the structural fragment ({})", scan.outside());
      return null;
    }
    Signature sig = scan.signature();
    Facts facts;
    try {
      facts = closure(sig, null, clock(settings)).facts();
    } catch (Beyond b) {
      LOG.debug("OWL reasoning by HermiT: the knowledge's closure meets {}", b.getMessage());
      return null;
    }
    Duration took = Duration.ofNanos(System.nanoTime() - start);
    LOG.debug("OWL reasoning by the structural closure (no HermiT): {} triples, {} terms, {} rules, closed in {} ms",
        kb.graph().size(), sig.kinds.size(), sig.rules.size(), took.toMillis());
    return new StructuralInferences(kb, settings, sig, facts, hermit, took);
  }

  @Override
  public synchronized Graph inferred() {
    if (baseInferred == null) {
      Graph g;
      try {
        g = ClosureGraph.of(sig, facts, hierarchiesFor(sig, facts, clock(settings)), settings, null, null, kb.graph(),
            null);
      } catch (Beyond b) {
        LOG.debug("inferred(): the hierarchies meet {}; HermiT answers", b.getMessage());
        g = hermit().inferred();
      }
      baseInferred = new GraphReadOnly(g);
    }
    return baseInferred;
  }

  @Override
  public synchronized Graph infer(Graph extraAssertions, Collection<String> individualIris,
      Collection<String> propertyIris) {
    Graph out = answer(extraAssertions, "infer", (s, f, clock) -> ClosureGraph.of(s, f,
        hierarchiesFor(s, f, clock), settings, individualIris, propertyIris, kb.graph(), extraAssertions));
    return out != null ? out : hermit().infer(extraAssertions, individualIris, propertyIris);
  }

  @Override
  public synchronized Graph materialize(Graph data) {
    return materialize(data, null, null);
  }

  @Override
  public synchronized Graph materialize(Graph data, Collection<String> individualIris,
      Collection<String> propertyIris) {
    long start = System.nanoTime();
    Graph out = answer(data, "materialize", (s, f, clock) -> ClosureGraph.of(s, f, hierarchiesFor(s, f, clock),
        settings, individualIris, propertyIris, kb.graph(), data));
    if (out == null) {
      return hermit().materialize(data, individualIris, propertyIris);
    }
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
    Entailment answer = answer(extraAssertions, "entailment",
        (s, f, clock) -> FactAnswer.of(s, f, fact, kb.graph(), extraAssertions, clock));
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

  /** One call's work over a signature and its facts, every closure of it ticking the call's one clock. */
  @FunctionalInterface
  private interface CallWork<T> {
    T apply(Signature s, Facts f, Runnable clock);
  }

  /**
   * One call's answer over the knowledge's closure with {@code extra} laid over it, or null when the extra
   * facts leave the fragment or the closure meets what it does not decide (HermiT answers then).
   */
  private <T> T answer(Graph extra, String call, CallWork<T> work) {
    Runnable clock = clock(settings);
    try {
      if (extra == null || extra.isEmpty()) {
        return work.apply(sig, facts, clock);
      }
      FragmentScan.Outcome o = FragmentScan.extend(sig, extra, kb.graph());
      if (!o.inside()) {
        LOG.debug("{}: the extra facts leave the structural fragment ({}); HermiT answers", call, o.outside());
        return null;
      }
      Signature s = o.signature();
      for (Triple claim : s.hierarchyClaims) {
        if (!baseHierarchies(clock).entails(claim.getSubject(), claim.getPredicate(), claim.getObject())) {
          LOG.debug("{}: the extra facts state a hierarchy the knowledge does not entail ({}); HermiT answers",
              call, claim);
          return null;
        }
      }
      return work.apply(s, closure(s, facts, clock).facts(), clock);
    } catch (Beyond b) {
      LOG.debug("{}: the closure meets {}; HermiT answers", call, b.getMessage());
      return null;
    }
  }

  /**
   * The hierarchies over {@code f} the settings ask for (null when neither): the knowledge's own, unless the
   * facts can move a class or a property in them (a chain or transitive property reads the facts, a
   * disjointness or functional property can make a class unsatisfiable through them) and {@code f} holds
   * extra facts.
   */
  private Hierarchies hierarchiesFor(Signature s, Facts f, Runnable clock) {
    if (!settings.classHierarchy() && !settings.propertyHierarchy()) {
      return null;
    }
    if (f != facts && s.rules.hierarchyDependsOnFacts()) {
      return Hierarchies.of(s, f, settings.classHierarchy(), settings.propertyHierarchy(), clock);
    }
    return baseHierarchies(clock);
  }

  /** The knowledge's own hierarchies, both, computed once (the extra facts' hierarchy triples are checked on them). */
  private Hierarchies baseHierarchies(Runnable clock) {
    if (hierarchies == null) {
      hierarchies = Hierarchies.of(sig, facts, true, true, clock);
    }
    return hierarchies;
  }

  /**
   * The closure of the signature's assertions over {@code parent} (null: the knowledge's own facts). Facts of
   * properties no rule reads stay out ({@link Rules#reads}): the answers find them among the asserted triples.
   */
  private static Closure closure(Signature s, Facts parent, Runnable clock) {
    Closure c = new Closure(s.rules, new Facts(parent), clock);
    s.types.forEach((a, cs) -> cs.forEach(k -> c.type(a, k)));
    for (Triple t : s.edges) {
      if (s.rules.reads(t.getPredicate())) {
        c.edge(t.getPredicate(), t.getSubject(), t.getObject());
      }
    }
    for (Triple t : s.values) {
      if (s.rules.reads(t.getPredicate())) {
        c.value(t.getPredicate(), t.getSubject(), t.getObject());
      }
    }
    return c.run();
  }

  /** One call's bound, as a task of HermiT's would have it ({@link ReasonerSettings#taskTimeout()}). */
  private static Runnable clock(ReasonerSettings settings) {
    return TaskClock.start("structural closure", settings);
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
