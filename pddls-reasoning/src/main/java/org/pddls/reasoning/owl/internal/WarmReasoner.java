package org.pddls.reasoning.owl.internal;

import java.time.Duration;
import java.util.Collection;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.Callable;
import java.util.stream.Collectors;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Triple;
import org.apache.jena.sparql.graph.GraphReadOnly;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.SourceSpan;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.internal.Graphs;
import org.pddls.reasoning.kb.internal.OfflineOwlApi;
import org.pddls.reasoning.owl.Entailment;
import org.pddls.reasoning.owl.InconsistentKnowledgeException;
import org.pddls.reasoning.owl.OwlInferences;
import org.pddls.reasoning.owl.ReasonerSettings;
import org.semanticweb.HermiT.Configuration;
import org.semanticweb.HermiT.Reasoner;
import org.semanticweb.HermiT.datatypes.MalformedLiteralException;
import org.semanticweb.owlapi.model.IRI;
import org.semanticweb.owlapi.model.OWLAxiom;
import org.semanticweb.owlapi.model.OWLNamedIndividual;
import org.semanticweb.owlapi.model.OWLOntology;
import org.semanticweb.owlapi.model.OWLOntologyManager;
import org.semanticweb.owlapi.model.parameters.Imports;
import org.semanticweb.owlapi.reasoner.InferenceType;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * One HermiT reasoner over one knowledge base's ontology, classified and realized once. Extra facts are
 * added to that ontology and HermiT is flushed; only the difference to the previous call's facts is
 * applied, so a control loop whose scene changes a little sends HermiT a little. The base axioms are never
 * removed.
 */
public final class WarmReasoner implements OwlInferences {

  private static final Logger LOG = LoggerFactory.getLogger(WarmReasoner.class);

  private final KnowledgeBase kb;
  private final ReasonerSettings settings;
  private final OWLOntologyManager manager;
  private final OWLOntology ontology;
  private final Set<OWLAxiom> baseAxioms;
  private final InertFacts inert;
  private final AboxAxioms abox;
  private final Reasoner reasoner;
  private final Map<String, Duration> timings;
  /** Every task over the ontology, its manager and HermiT, one at a time, each bounded by the deadline. */
  private final Watchdog watchdog;
  private final ExtraAxioms extra;
  /** Whether HermiT may lag behind the ontology: an update stopped between its change and its flush. */
  private boolean unflushed;
  /** What the last materialization pushed to HermiT, and what it inferred from it (see withoutOwnInferences). */
  private Graph lastPremises;
  private Graph lastInferred;
  private final RecentMaterializations recent = new RecentMaterializations();
  private Graph baseInferred;

  private WarmReasoner(KnowledgeBase kb, ReasonerSettings settings, OWLOntologyManager manager,
      OWLOntology ontology, Reasoner reasoner, Map<String, Duration> timings, Watchdog watchdog, Base base) {
    this.kb = kb;
    this.settings = settings;
    this.manager = manager;
    this.ontology = ontology;
    this.baseAxioms = base.axioms();
    this.inert = base.inert();
    this.abox = base.abox();
    this.reasoner = reasoner;
    this.timings = Collections.unmodifiableMap(timings);
    this.watchdog = watchdog;
    this.extra = new ExtraAxioms(manager, ontology);
  }

  /** What the calls compare their facts with: the base ontology's axioms and signature, read once. */
  private record Base(Set<OWLAxiom> axioms, InertFacts inert, AboxAxioms abox) {
    static Base of(OWLOntology ontology, OWLOntologyManager manager) {
      Set<OWLAxiom> axioms = ontology.axioms().collect(Collectors.toUnmodifiableSet());
      InertFacts inert = new InertFacts(
          axioms.stream().filter(OWLAxiom::isLogicalAxiom).flatMap(OWLAxiom::signature)
              .map(e -> e.getIRI().toString()).collect(Collectors.toSet()),
          axioms.stream().flatMap(OWLAxiom::individualsInSignature)
              .map(e -> e.getIRI().toString()).collect(Collectors.toSet()));
      return new Base(axioms, inert, new AboxAxioms(ontology, manager.getOWLDataFactory()));
    }
  }

  /**
   * Every step in proportion to the knowledge (the mapping to OWL, the profile check, HermiT's loading,
   * classification and realization, reading the base's signature) is a task of one {@link Watchdog}, so
   * preparing ends by the deadline; a task left running is the only user of what this call then drops.
   */
  public static WarmReasoner prepare(KnowledgeBase kb, ReasonerSettings settings, ErrorHandler handler) {
    Map<String, Duration> timings = new LinkedHashMap<>();
    Watchdog watchdog = new Watchdog();
    OWLOntologyManager manager = OfflineOwlApi.manager();
    OWLOntology ontology =
        timed(timings, "bridge", () -> watchdog.run("bridging to OWL", settings, () -> {},
            () -> OntologyBridge.toOntology(manager, kb.graph(), Collections.emptyIterator())));
    if (settings.checkProfile()) {
      timed(timings, "profile", () -> {
        ProfileCheck.report(watchdog.run("profile check", settings, () -> {}, () -> ProfileCheck.violations(ontology)),
            ProfileCheck.label(kb), settings.maxProfileWarnings(), handler);
        return null;
      });
    }
    Configuration c = new Configuration();
    c.individualTaskTimeout = settings.taskTimeout().toMillis();
    c.throwInconsistentOntologyException = false;
    c.ignoreUnsupportedDatatypes = true;
    c.bufferChanges = true;
    Reasoner[] holder = new Reasoner[1];
    Runnable interrupt = () -> {
      if (holder[0] != null) {
        holder[0].interrupt();
      }
    };
    Reasoner reasoner;
    try {
      reasoner = timed(timings, "load", () -> watchdog.run("loading", settings, interrupt,
          () -> new Reasoner(c, ontology)));
    } catch (MalformedLiteralException e) {
      throw illTyped(e, ProfileCheck.label(kb));
    }
    holder[0] = reasoner;
    boolean consistent = timed(timings, "consistency",
        () -> watchdog.run("consistency check", settings, reasoner::interrupt, reasoner::isConsistent));
    if (!consistent) {
      reasoner.dispose();
      throw Explainer.inconsistent(watchdog, ontology, kb, null, settings.deadline().bound(settings.explanationTimeout()));
    }
    timed(timings, "classify", () -> watchdog.run("classification", settings, reasoner::interrupt, () -> {
      reasoner.precomputeInferences(InferenceType.CLASS_HIERARCHY, InferenceType.OBJECT_PROPERTY_HIERARCHY);
      return null;
    }));
    timed(timings, "realize", () -> watchdog.run("realization", settings, reasoner::interrupt, () -> {
      reasoner.precomputeInferences(InferenceType.CLASS_ASSERTIONS);
      return null;
    }));
    Base base = timed(timings, "index", () -> watchdog.run("indexing the knowledge", settings, () -> {},
        () -> Base.of(ontology, manager)));
    LOG.debug("HermiT prepared {} axioms: {}", base.axioms().size(), timings);
    return new WarmReasoner(kb, settings, manager, ontology, reasoner, timings, watchdog, base);
  }

  @Override
  public synchronized Graph inferred() {
    if (baseInferred == null) {
      baseInferred = new GraphReadOnly(inferFor(null, null, null, null));
    }
    return baseInferred;
  }

  @Override
  public synchronized Graph infer(Graph extraAssertions, Collection<String> individualIris,
      Collection<String> propertyIris) {
    return inferFor(extraAssertions, extraAssertions, individualIris, propertyIris);
  }

  @Override
  public synchronized Graph materialize(Graph data) {
    return materialize(data, null, null);
  }

  @Override
  public synchronized Graph materialize(Graph data, Collection<String> individualIris,
      Collection<String> propertyIris) {
    long start = System.nanoTime();
    // The caller's graphs, read on its thread: a clock in the loops instead of a watchdog task.
    TaskClock clock = TaskClock.start("reading the facts", settings);
    Graph pushed = withoutOwnInferences(inert.extraOf(data, kb.graph(), clock), clock);
    Set<OWLAxiom> wanted = pushed.isEmpty() ? Set.of() : extraAxioms(pushed);
    Set<String> individuals = individualIris == null ? null : Set.copyOf(individualIris);
    Set<String> properties = propertyIris == null ? null : Set.copyOf(propertyIris);
    Graph known = recent.find(wanted, individuals, properties, data);
    LOG.debug("materialize: {} triples, {} pushed to HermiT ({}), in {} ms", data.size(), pushed.size(),
        known != null ? "asked before" : "new", (System.nanoTime() - start) / 1_000_000);
    Graph out;
    if (known != null) {
      out = Graphs.newGraph();
      known.find().forEachRemaining(out::add);
    } else {
      // data as what the caller asserts: with the knowledge base's triples, it is the asserted + extra triples.
      out = inferFor(pushed, wanted, data, individualIris, propertyIris);
      recent.remember(wanted, individuals, properties, data, out);
    }
    lastPremises = pushed;
    // A copy: the caller may change the graph it gets.
    lastInferred = Graphs.newGraph();
    out.find().forEachRemaining(lastInferred::add);
    return out;
  }


  /**
   * {@code extra} without what the previous materialization inferred, when that one's premises are all still
   * in {@code extra}: those triples are entailed by the base and the premises, so they add nothing to what
   * HermiT entails (and pushing them anyway made the second OWL step of OWL → CP → OWL send the first step's
   * class hierarchy and types back to HermiT, a reload each time, since the extra axioms then differed
   * between the two steps).
   */
  private Graph withoutOwnInferences(Graph extra, TaskClock clock) {
    if (lastInferred == null || lastInferred.isEmpty() || lastPremises.size() > extra.size()
        || !lastPremises.find().filterDrop(t -> {
          clock.tick();
          return extra.contains(t);
        }).toList().isEmpty()) {
      return extra;
    }
    Graph kept = Graphs.newGraph();
    extra.find().filterDrop(t -> {
      clock.tick();
      return lastInferred.contains(t);
    }).forEachRemaining(kept::add);
    return kept;
  }

  @Override
  public boolean inert(Graph data, Collection<Triple> facts) {
    return inert.allInert(data, facts, kb.graph());
  }

  @Override
  public Map<String, Duration> timings() {
    return timings;
  }

  @Override
  public synchronized Entailment entailment(Graph extraAssertions, Triple fact) {
    watchdog.settle("entailment check", settings);
    OWLAxiom[] question = FactAxioms.of(manager.getOWLDataFactory(), ontology, fact);
    useExtra(extraAssertions);
    if (question == null) {
      return Entailment.NOT_ENTAILED;
    }
    return watchdog.run("entailment check", settings, reasoner::interrupt, () -> {
      if (reasoner.isEntailed(question[0])) {
        return Entailment.ENTAILED;
      }
      return reasoner.isEntailed(question[1]) ? Entailment.CONTRADICTED : Entailment.NOT_ENTAILED;
    });
  }

  /**
   * Null individuals: every named individual of the ontology with the extra facts; null properties: every
   * object property. {@code extra} goes to HermiT; {@code known} (a superset) is what the caller asserts, left
   * out of the result.
   */
  private Graph inferFor(Graph extra, Graph known, Collection<String> individualIris,
      Collection<String> propertyIris) {
    return inferFor(extra, extra == null || extra.isEmpty() ? Set.of() : extraAxioms(extra), known, individualIris,
        propertyIris);
  }

  /** {@code wanted}: the axioms of {@code extra} that the base lacks. */
  private Graph inferFor(Graph extra, Set<OWLAxiom> wanted, Graph known, Collection<String> individualIris,
      Collection<String> propertyIris) {
    long start = System.nanoTime();
    useExtra(extra, wanted);
    long used = System.nanoTime();
    Set<String> properties = propertyIris == null ? null : Set.copyOf(propertyIris);
    int[] asked = new int[1];
    Graph out = watchdog.run("materialization", settings, reasoner::interrupt, () -> {
      Set<OWLNamedIndividual> individuals = individuals(individualIris);
      asked[0] = individuals.size();
      long all = individualIris == null ? individuals.size() : ontology.individualsInSignature(Imports.INCLUDED).count();
      return new Materializer(reasoner, ontology, settings, kb.graph(), known).run(individuals, properties, all);
    });
    LOG.debug("HermiT: bridge + update + consistency {} ms, materialization {} ms ({} individuals)",
        (used - start) / 1_000_000, (System.nanoTime() - used) / 1_000_000, asked[0]);
    return out;
  }

  /** Makes the ontology the base plus {@code extra}, and checks that it is still consistent. */
  private void useExtra(Graph extra) {
    useExtra(extra, extra == null || extra.isEmpty() ? Set.of() : extraAxioms(extra));
  }

  private void useExtra(Graph extra, Set<OWLAxiom> wanted) {
    applyExtra(wanted);
    boolean consistent = watchdog.run("consistency check", settings, reasoner::interrupt, reasoner::isConsistent);
    if (!consistent) {
      throw Explainer.inconsistent(watchdog, ontology, kb, extra,
          settings.deadline().bound(settings.explanationTimeout()));
    }
  }

  /**
   * The axioms of {@code extra} that the base lacks: built directly for plain ABox triples, else by the OWL
   * API's RDF mapping (in a scratch ontology of this manager); a task, since both take time in proportion to
   * the facts.
   */
  private Set<OWLAxiom> extraAxioms(Graph extra) {
    return watchdog.run("bridging facts to OWL", settings, () -> {}, () -> {
      Set<OWLAxiom> direct = abox.of(extra);
      Set<OWLAxiom> all = direct != null ? direct : OntologyBridge.axiomsOf(manager, ontology, extra);
      return all.stream().filter(a -> !baseAxioms.contains(a)).collect(Collectors.toSet());
    });
  }

  /**
   * Makes the ontology the base plus {@code wanted} and HermiT current with it: one task, since the OWL API
   * indexes each axiom changed; stopped at the deadline between steps of the change, or in HermiT's flush,
   * the next update starts from what the ontology then holds.
   */
  private void applyExtra(Set<OWLAxiom> wanted) {
    // Most calls of a control loop change nothing: answered here, without a thread.
    watchdog.settle("update", settings);
    if (!unflushed && extra.holds(wanted)) {
      return;
    }
    watchdog.run("update", settings, reasoner::interrupt, () -> {
      long start = System.nanoTime();
      unflushed = true;
      ExtraAxioms.Change change = extra.change(wanted);
      boolean incremental = reasoner.canProcessPendingChangesIncrementally();
      reasoner.flush();
      reasoner.precomputeInferences(InferenceType.CLASS_HIERARCHY, InferenceType.CLASS_ASSERTIONS);
      unflushed = false;
      if (LOG.isDebugEnabled()) {
        LOG.debug("HermiT update (+{} -{} axioms, incremental={}) in {} ms; added e.g. {}", change.added().size(),
            change.removed(), incremental, (System.nanoTime() - start) / 1_000_000,
            change.added().stream().limit(3).toList());
      }
      return null;
    });
  }

  /** What the ontology holds beyond the base once no task runs: the facts of the last update, or of its part done. */
  synchronized Set<OWLAxiom> heldExtra() {
    watchdog.settle("update", settings);
    return extra.held();
  }

  private Set<OWLNamedIndividual> individuals(Collection<String> iris) {
    if (iris == null) {
      return ontology.individualsInSignature(Imports.INCLUDED).collect(Collectors.toCollection(LinkedHashSet::new));
    }
    var df = manager.getOWLDataFactory();
    return iris.stream().map(i -> df.getOWLNamedIndividual(IRI.create(i)))
        .collect(Collectors.toCollection(LinkedHashSet::new));
  }

  /**
   * HermiT refuses a literal outside its datatype's lexical space (e.g. {@code "abc"^^xsd:integer}) while
   * loading (its exception passes through {@link Watchdog} as it is): in OWL such a literal denotes nothing,
   * so the knowledge has no model. Bad input, not a failure of ours; the reader's warning before it names
   * the file, line and column.
   */
  private static InconsistentKnowledgeException illTyped(MalformedLiteralException e, String where) {
    String message = e.getMessage();
    return new InconsistentKnowledgeException(List.of(Diagnostic.error(new SourceSpan(where, 0, 0, 0, 0),
        "ill-typed-literal",
        "the knowledge has no model: " + message + " (a literal outside its datatype's lexical space is a"
            + " contradiction in OWL)",
        "fix the literal's lexical form or its datatype (the warning above says where it is)")), List.of());
  }

  private static <T> T timed(Map<String, Duration> timings, String step, Callable<T> work) {
    long start = System.nanoTime();
    try {
      return work.call();
    } catch (RuntimeException e) {
      throw e;
    } catch (Exception e) {
      throw new IllegalStateException(e);
    } finally {
      timings.put(step, Duration.ofNanos(System.nanoTime() - start));
    }
  }

}
