package org.pddls.reasoning.ask;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import java.util.stream.Stream;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.InputException;
import org.pddls.core.diag.Severity;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Formula;
import org.pddls.core.model.Not;
import org.pddls.core.model.ObjectName;
import org.pddls.core.model.PddlNames;
import org.pddls.core.model.PredicateDeclaration;
import org.pddls.core.model.Problem;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.model.Term;
import org.pddls.core.model.TypedName;
import org.pddls.core.parser.ParserSettings;
import org.pddls.core.parser.PddlParser;
import org.pddls.jena.context.LinkedNames;
import org.pddls.jena.context.SymbolKind;
import org.pddls.reasoning.KnowledgeReasoner;
import org.pddls.reasoning.PddlTriples;
import org.pddls.reasoning.ReasoningRequest;
import org.pddls.reasoning.ReasoningResult;
import org.pddls.reasoning.cp.EstablishedFact;
import org.pddls.reasoning.owl.Entailment;
import org.pddls.reasoning.pipeline.Provenance;

/**
 * Asking the knowledge about ground PDDLS literals, as {@code pddls ask} and the service's {@code POST /ask}
 * do: {@link #parse} reads and grounds each literal through the domain's and problem's contexts, {@link
 * #request} is the reasoning request that answers them (the problem's objects and init facts asserted, the
 * OWL steps focused on what is asked), and {@link #answer} reads each literal's answer and reason from the
 * result.
 *
 * <pre>{@code
 * List<LiteralQuestion> qs = new ArrayList<>();
 * LiteralQuestions.parse("(on a b)", "LITERAL 1", domain, problem, names, handler).ifPresent(qs::add);
 * ReasoningResult r = reasoner.reason(LiteralQuestions.request(qs, domain, problem, names, "problem.pddls")
 *     .build(), handler);
 * qs.forEach(q -> System.out.println(LiteralQuestions.answer(q, r).line()));
 * }</pre>
 */
public final class LiteralQuestions {

  private LiteralQuestions() {}

  /**
   * Parses and grounds one literal; every problem with it is reported at {@code source} (bad syntax, not a
   * literal, unknown predicate or object, wrong arity, a variable, a name without an IRI).
   *
   * @param domain the domain whose predicates and context name the literal's symbols; null when none was given
   *     (then every literal is reported {@code no-iri})
   * @param problem a problem of the domain whose objects the arguments must be, or null (any name with an IRI)
   * @param names the IRIs the contexts of the domain (and problem) give
   * @return the question, or empty when something was reported as an error
   */
  public static Optional<LiteralQuestion> parse(String literal, String source, Domain domain, Problem problem,
      LinkedNames names, ErrorHandler handler) {
    String text = literal.strip();
    Counting reporter = new Counting(handler);
    Formula goal = read(text, source, reporter);
    if (goal == null) {
      return Optional.empty();
    }
    boolean negated = goal instanceof Not;
    Formula inner = goal instanceof Not n ? n.operand() : goal;
    if (!(inner instanceof Atom atom)) {
      reporter.error(source, "not-a-literal", "'" + text + "' is not a literal: give (p a b) or (not (p a b))", "");
      return Optional.empty();
    }
    if (domain == null) {
      reporter.error(source, "no-iri", "'" + atom.predicate() + "' has no IRI: no context was given",
          "give --domain (and --problem) whose :context maps the names");
      return Optional.empty();
    }
    int before = reporter.errors;
    PredicateDeclaration declared = domain.predicates().stream()
        .filter(p -> PddlNames.same(p.name(), atom.predicate())).findFirst().orElse(null);
    if (declared == null) {
      reporter.error(source, "unknown-name", "unknown predicate '" + atom.predicate() + "'",
          "the domain declares " + domain.predicates().stream().map(PredicateDeclaration::name).toList());
    } else if (declared.arity() != atom.arguments().size()) {
      reporter.error(source, "arity", "'" + atom.predicate() + "' takes " + declared.arity() + " argument"
          + (declared.arity() == 1 ? "" : "s") + ", " + atom.arguments().size() + " given", "");
    }
    Optional<String> predicate = names.iriOf(SymbolKind.PREDICATE, atom.predicate());
    if (declared != null && predicate.isEmpty()) {
      reporter.error(source, "no-iri", "predicate '" + atom.predicate() + "' has no IRI",
          "map it in the domain's :context");
    }
    List<Node> arguments = new ArrayList<>();
    for (Term t : atom.arguments()) {
      if (!(t instanceof ObjectName o)) {
        reporter.error(source, "not-ground", "'" + text + "' is not ground: objects only, no variables", "");
        continue;
      }
      if (problem != null && !declares(problem, domain, o.name())) {
        reporter.error(source, "unknown-name", "unknown object '" + o.name() + "'",
            "neither an object of the problem nor a constant of the domain");
        continue;
      }
      Optional<String> iri = PddlTriples.objectIri(names, o.name());
      if (iri.isEmpty()) {
        reporter.error(source, "no-iri", "object '" + o.name() + "' has no IRI", "map it in a :context");
      } else {
        arguments.add(NodeFactory.createURI(iri.get()));
      }
    }
    if (reporter.errors > before) {
      return Optional.empty();
    }
    return Optional.of(new LiteralQuestion(text, negated, predicate.get(), arguments,
        PddlTriples.tripleOf(atom, names)));
  }

  /**
   * The reasoning request that answers {@code questions}: the problem's objects and init facts asserted (as
   * {@code problemSource}) when both a domain and a problem are given, the domain's signatures when only a
   * domain is; the OWL steps focused on the literals' arguments (and the problem's objects and the domain's
   * constants) and the binary predicates asked. The caller may add more asserted graphs before building it.
   */
  public static ReasoningRequest.Builder request(List<LiteralQuestion> questions, Domain domain, Problem problem,
      LinkedNames names, String problemSource) {
    ReasoningRequest.Builder request = ReasoningRequest.builder();
    if (domain != null && problem != null) {
      request.problem(domain, problem, names, problemSource);
    } else if (domain != null) {
      request.domain(domain, names);
    }
    // Only the individuals and predicates asked matter to the OWL steps (with rules, the knowledge's
    // reasoner materializes everything for them first: a rule may need any inferred fact).
    return request.focus(individualsAsked(questions, problem, domain, names), propertiesAsked(questions));
  }

  /** The answer to {@code question} in {@code result}, with its reason. */
  public static LiteralAnswer answer(LiteralQuestion question, ReasoningResult result) {
    if (question.triple().isEmpty()) {
      // 0-ary and n-ary facts: only a rule can establish them, OWL has no assertion for them.
      Optional<EstablishedFact> fact = result.established(question.predicate(), question.arguments());
      return fact.map(f -> of(question, Entailment.ENTAILED, "established by rule " + f.rule().id()))
          .orElseGet(() -> of(question, Entailment.NOT_ENTAILED,
              "no rule establishes it (OWL cannot state facts of this arity)"));
    }
    Optional<Provenance> known = result.provenanceOf(question.triple().get());
    if (known.isPresent()) {
      return of(question, Entailment.ENTAILED, describe(known.get()));
    }
    return switch (result.entailment(question.triple().get())) {
      case ENTAILED -> of(question, Entailment.ENTAILED, "inferred by " + KnowledgeReasoner.OWL_REASONER);
      case CONTRADICTED -> of(question, Entailment.CONTRADICTED,
          "its negation is inferred by " + KnowledgeReasoner.OWL_REASONER);
      case NOT_ENTAILED -> of(question, Entailment.NOT_ENTAILED,
          "neither it nor its negation follows from the knowledge (open world: unknown, not false)");
    };
  }

  /**
   * The individuals HermiT materializes for: the literals' arguments, plus the problem's objects and the
   * domain's constants when a problem is given. Never every named individual of the knowledge, so the
   * object property assertions among them are decided pair by pair (see the owl package).
   */
  private static Set<String> individualsAsked(List<LiteralQuestion> questions, Problem problem, Domain domain,
      LinkedNames names) {
    Set<String> iris = new LinkedHashSet<>();
    questions.forEach(q -> q.arguments().forEach(a -> iris.add(a.getURI())));
    if (problem != null && domain != null) {
      Stream.concat(problem.objects().stream(), domain.constants().stream())
          .forEach(o -> PddlTriples.objectIri(names, o.name()).ifPresent(iris::add));
    }
    return iris;
  }

  /** The object properties HermiT materializes: the binary predicates asked about. */
  private static Set<String> propertiesAsked(List<LiteralQuestion> questions) {
    Set<String> iris = new LinkedHashSet<>();
    questions.stream().filter(q -> q.arguments().size() == 2).forEach(q -> iris.add(q.predicate()));
    return iris;
  }

  /** The core parser reads the literal as the goal of a tiny problem; positions are mapped back. */
  private static Formula read(String text, String source, Counting reporter) {
    if (!balanced(text, source, reporter)) {
      return null;
    }
    String wrapped = "(define (problem pddls-ask) (:domain pddls-ask) (:init) (:goal\n" + text + "\n))";
    List<Diagnostic> seen = new ArrayList<>();
    try {
      Problem p = PddlParser.create(ParserSettings.DEFAULT).parseProblem(wrapped, source, seen::add);
      seen.forEach(d -> reporter.report(onLiteralLine(d)));
      return p.goal();
    } catch (InputException e) {
      seen.forEach(d -> reporter.report(onLiteralLine(d)));
      e.diagnostics().forEach(d -> reporter.report(onLiteralLine(d)));
      if (e.diagnostics().isEmpty() && seen.isEmpty()) {
        reporter.error(source, "literal-syntax", "cannot read '" + text + "': " + e.getMessage(), "");
      }
      return null;
    }
  }

  /**
   * Whether the literal's parentheses pair up; else one error in the literal's own terms, at its column (the
   * parser would report it against the problem the literal is wrapped in, which the user never wrote).
   */
  private static boolean balanced(String text, String source, Counting reporter) {
    int depth = 0;
    for (int i = 0; i < text.length(); i++) {
      char c = text.charAt(i);
      if (c == '(') {
        depth++;
      } else if (c == ')' && --depth < 0) {
        reporter.report(Diagnostic.error(SourceSpan.at(source, 1, i + 1), "literal-syntax",
            "a ')' closes nothing in '" + text + "'", "give one literal: (p a b) or (not (p a b))"));
        return false;
      }
    }
    if (depth > 0) {
      reporter.report(Diagnostic.error(SourceSpan.at(source, 1, text.length() + 1), "literal-syntax",
          "'" + text + "' lacks " + depth + " closing ')'", "close every '(' of the literal"));
      return false;
    }
    return true;
  }

  /** Line 2 of the wrapped text is the literal: report it as line 1 of the literal's source. */
  private static Diagnostic onLiteralLine(Diagnostic d) {
    SourceSpan s = d.span();
    int line = s.line() >= 2 ? s.line() - 1 : s.line();
    int endLine = s.endLine() >= 2 ? s.endLine() - 1 : s.endLine();
    return new Diagnostic(d.severity(), new SourceSpan(s.file(), line, s.column(), endLine, s.endColumn()),
        d.code(), d.message(), d.hint());
  }

  private static boolean declares(Problem problem, Domain domain, String name) {
    return problem.objects().stream().map(TypedName::name).anyMatch(n -> PddlNames.same(n, name))
        || domain.constants().stream().map(TypedName::name).anyMatch(n -> PddlNames.same(n, name));
  }

  /** For {@code (not X)} the answer is X's turned around, the reason X's. */
  private static LiteralAnswer of(LiteralQuestion q, Entailment ofAtom, String reason) {
    Entailment e = !q.negated() ? ofAtom : switch (ofAtom) {
      case ENTAILED -> Entailment.CONTRADICTED;
      case CONTRADICTED -> Entailment.ENTAILED;
      case NOT_ENTAILED -> Entailment.NOT_ENTAILED;
    };
    return new LiteralAnswer(q, e, (q.negated() ? "the atom: " : "") + reason);
  }

  private static String describe(Provenance p) {
    if (p instanceof Provenance.Asserted a) {
      return "asserted in " + String.join(", ", a.sources());
    }
    if (p instanceof Provenance.Inferred i) {
      return "inferred by " + i.reasoner()
          + (i.round() == 0 ? "" : " after the conditional predicates (round " + i.round() + ")");
    }
    return "established by rule " + ((Provenance.Established) p).rule();
  }

  /** Passes every diagnostic on and counts the errors among them. */
  private static final class Counting implements ErrorHandler {
    private final ErrorHandler handler;
    private int errors;

    Counting(ErrorHandler handler) {
      this.handler = handler;
    }

    @Override
    public void report(Diagnostic d) {
      if (d.severity() != Severity.WARNING) {
        errors++;
      }
      handler.report(d);
    }

    void error(String source, String code, String message, String hint) {
      report(Diagnostic.error(new SourceSpan(source, 0, 0, 0, 0), code, message, hint));
    }
  }
}
