package org.pddls.reasoning;

import java.util.Collection;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import org.apache.jena.graph.Graph;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.jena.context.LinkedNames;
import org.pddls.reasoning.cp.PredicateSignature;

/**
 * What one {@link KnowledgeReasoner#reason} run starts from beyond the knowledge, and what it focuses on.
 * Immutable; build with {@link #builder()}.
 *
 * <ul>
 *   <li>a domain (its predicates' arities and IRIs are the conditional predicates' signatures) and
 *       optionally a problem, named through {@code names}: the problem's objects ({@code rdf:type} of their
 *       bound types) and positive unary and binary init facts are asserted, under the name {@code
 *       problemSource} in provenance ({@link PddlTriples} says how atoms become triples);
 *   <li>more asserted graphs, each under its own name, and signatures of predicates no domain declares;
 *   <li>the focus of the OWL steps: everything (default), or only inferences about some individuals and
 *       object properties ({@link Builder#focus}, {@link Builder#focusOnProblem}).
 * </ul>
 */
public final class ReasoningRequest {

  private final Domain domain;
  private final Problem problem;
  private final LinkedNames names;
  private final String problemSource;
  private final Map<String, Graph> graphs;
  private final List<PredicateSignature> signatures;
  private final Set<String> individuals;
  private final Set<String> properties;
  private final boolean focusOnProblem;
  private final boolean narrowAfterRules;

  private ReasoningRequest(Builder b) {
    this.domain = b.domain;
    this.problem = b.problem;
    this.names = b.names;
    this.problemSource = b.problemSource;
    this.graphs = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(b.graphs));
    this.signatures = List.copyOf(b.signatures);
    this.individuals = b.individuals == null ? null : Set.copyOf(b.individuals);
    this.properties = b.properties == null ? null : Set.copyOf(b.properties);
    this.focusOnProblem = b.focusOnProblem;
    this.narrowAfterRules = b.narrowAfterRules;
  }

  public static Builder builder() {
    return new Builder();
  }

  /** Nothing beyond the knowledge, everything materialized. */
  public static ReasoningRequest knowledgeOnly() {
    return builder().build();
  }

  public Domain domain() {
    return domain;
  }

  public Problem problem() {
    return problem;
  }

  public LinkedNames names() {
    return names;
  }

  public String problemSource() {
    return problemSource;
  }

  /** Name → graph, in the order added. */
  public Map<String, Graph> graphs() {
    return graphs;
  }

  /** Signatures of conditional predicates beyond the domain's (for knowledge without PDDL). */
  public List<PredicateSignature> signatures() {
    return signatures;
  }

  /** The individuals the OWL steps infer about, or null for all (see {@link #focusOnProblem()}). */
  public Set<String> individuals() {
    return individuals;
  }

  /** The object properties the OWL steps materialize assertions of, or null for all. */
  public Set<String> properties() {
    return properties;
  }

  public boolean focusOnProblem() {
    return focusOnProblem;
  }

  public boolean narrowAfterRules() {
    return narrowAfterRules;
  }

  /** Builds a {@link ReasoningRequest}; not thread-safe. */
  public static final class Builder {
    private Domain domain;
    private Problem problem;
    private LinkedNames names;
    private String problemSource;
    private final Map<String, Graph> graphs = new LinkedHashMap<>();
    private final List<PredicateSignature> signatures = new java.util.ArrayList<>();
    private Set<String> individuals;
    private Set<String> properties;
    private boolean focusOnProblem;
    private boolean narrowAfterRules;

    private Builder() {}

    /** A domain alone: its constants and its predicates' signatures. */
    public Builder domain(Domain domain, LinkedNames names) {
      this.domain = Objects.requireNonNull(domain, "domain");
      this.names = Objects.requireNonNull(names, "names");
      return this;
    }

    /** A problem of {@code domain}: its objects and init facts asserted as {@code source} in provenance. */
    public Builder problem(Domain domain, Problem problem, LinkedNames names, String source) {
      domain(domain, names);
      this.problem = Objects.requireNonNull(problem, "problem");
      this.problemSource = Objects.requireNonNull(source, "source");
      return this;
    }

    /** One more asserted graph, named {@code name} in provenance. */
    public Builder assertGraph(String name, Graph graph) {
      graphs.put(Objects.requireNonNull(name, "name"), Objects.requireNonNull(graph, "graph"));
      return this;
    }

    /**
     * Arities (and candidates) of conditional predicates no domain declares: a rule's predicate without a
     * signature is evaluated with the arity its query gives.
     */
    public Builder signatures(Collection<PredicateSignature> value) {
      signatures.addAll(value);
      return this;
    }

    /**
     * The OWL steps infer about these individuals and materialize these object properties only (null: all);
     * the property assertions among a few individuals are then decided pair by pair. With conditional
     * predicates in the knowledge the first step still materializes everything (a rule may need any
     * inferred fact); the steps after the rules are narrowed only with {@link #narrowAfterRules}.
     */
    public Builder focus(Collection<String> individualIris, Collection<String> propertyIris) {
      this.individuals = individualIris == null ? null : new LinkedHashSet<>(individualIris);
      this.properties = propertyIris == null ? null : new LinkedHashSet<>(propertyIris);
      this.focusOnProblem = false;
      return this;
    }

    /**
     * {@link #focus} on the problem's objects and the domain's constants that have IRIs, and the domain's
     * binary predicates bound to IRIs, narrowed after the rules too: what a resolution can add to a problem.
     */
    public Builder focusOnProblem() {
      this.focusOnProblem = true;
      this.narrowAfterRules = true;
      return this;
    }

    public Builder narrowAfterRules(boolean value) {
      this.narrowAfterRules = value;
      return this;
    }

    public ReasoningRequest build() {
      return new ReasoningRequest(this);
    }
  }
}
