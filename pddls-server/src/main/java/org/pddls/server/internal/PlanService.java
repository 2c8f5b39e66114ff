package org.pddls.server.internal;

import jakarta.json.JsonArrayBuilder;
import jakarta.json.JsonObjectBuilder;
import java.io.StringReader;
import java.io.StringWriter;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.pddls.core.check.CheckSettings;
import org.pddls.core.check.ModelChecker;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Domain;
import org.pddls.core.model.ObjectName;
import org.pddls.core.model.Problem;
import org.pddls.core.model.Term;
import org.pddls.core.model.Variable;
import org.pddls.core.plan.Plan;
import org.pddls.core.plan.PlanText;
import org.pddls.jena.context.ContextResolver;
import org.pddls.jena.context.LinkedNames;
import org.pddls.jena.plan.LinkedPlan;
import org.pddls.jena.plan.PlanDocuments;
import org.pddls.planner.Planner;
import org.pddls.planner.PlannerOption;
import org.pddls.planner.PlannerProvider;
import org.pddls.planner.PlannerRegistry;
import org.pddls.planner.PlannerRequest;
import org.pddls.planner.PlannerSettings;
import org.pddls.planner.PlanningException;
import org.pddls.planner.PlanningResult;
import org.pddls.planner.SearchAlgorithm;
import org.pddls.planner.UnsupportedFeatureException;
import org.pddls.reasoning.kb.KnowledgeFormat;
import org.pddls.resolver.AddedFact;
import org.pddls.resolver.CallContext;
import org.pddls.resolver.Resolution;
import org.pddls.server.SkillSource;

/**
 * {@code POST /plan} as {@code pddls plan} does it, on a worker's warm resolver: read the texts (each under
 * its request name, so that diagnostics say {@code problem}, {@code domains[0]}, {@code knowledge[1]}),
 * resolve with the request's knowledge as this call's scene only, plan, and answer the outcome as data.
 */
final class PlanService {

  /** Planners a request may choose: external ones run installed programs, never a request's command. */
  static final List<String> OFFERED = List.of("embedded", "fast-downward", "enhsp");

  private final Optional<SkillSource> skills;
  private final Metrics metrics;
  private final long plannerMemory;
  /** Clients send the same domains (often the same problem) again and again. */
  private final ParseCache parseCache = new ParseCache(64);

  PlanService(Optional<SkillSource> skills, Metrics metrics, int workers) {
    this.skills = skills;
    this.metrics = metrics;
    this.plannerMemory = Math.max(1, PlannerSettings.heapShare(PlannerSettings.DEFAULT_MEMORY_SHARE) / workers);
  }

  long plannerMemory() {
    return plannerMemory;
  }

  Answer plan(PlanRequest request, Warm warm, Call call) {
    long start = System.nanoTime();
    Diagnostics diagnostics = new Diagnostics();
    ParsedRequest parsed = ParsedRequest.of(request, diagnostics, parseCache);
    Problem problem = parsed.problem();
    List<Domain> domains = new ArrayList<>(parsed.domains());
    CallContext.Builder context = CallContext.builder()
        .timeout(call.remaining()).cancelled(() -> call.cancelled() || call.expired());
    for (int i = 0; i < request.knowledge().size(); i++) {
      PlanRequest.Knowledge k = request.knowledge().get(i);
      String name = "knowledge[" + i + "]";
      KnowledgeFormat format = k.format() == null ? null : KnowledgeFormat.byExtension("x." + k.format()).orElse(null);
      if (k.format() != null && format == null) {
        diagnostics.report(Diagnostic.error(at(name), "bad-knowledge-format",
            "unknown knowledge format '" + k.format() + "'", "use turtle, nt, rdfxml, jsonld, ofn, omn or owx"));
        continue;
      }
      try {
        context.scene(name, k.text(), format);
      } catch (InputException e) {
        diagnostics.with(e);
      }
    }
    Planner planner = planner(request, call, diagnostics);
    if (diagnostics.hasErrors()) {
      return Answer.invalid(diagnostics.errors());
    }
    String selection = "given";
    if (domains.isEmpty()) {
      if (skills.isEmpty()) {
        return Answer.invalid(List.of(Diagnostic.error(at("request"), "no-domains",
            "the request has no domains and the server has no skill repository",
            "send the domains with the problem, or start the server with a repository")));
      }
      try {
        domains.addAll(skills.get().domainsFor(problem, request.allSkills() ? List.of() : request.skills(),
            diagnostics));
        selection = request.allSkills() ? "all" : request.skills().isEmpty() ? "relevant" : "named";
      } catch (InputException e) {
        return Answer.invalid(diagnostics.with(e));
      }
    }
    Domain domain;
    Problem plain;
    List<LinkedNames> names;
    List<AddedFact> added = List.of();
    long resolveStart = System.nanoTime();
    if (warm.hasKnowledge() || !request.knowledge().isEmpty() || domains.size() > 1) {
      try {
        Resolution resolution = warm.resolver().resolve(domains, problem, context.build(), diagnostics);
        domain = resolution.domain();
        plain = resolution.problem();
        names = List.of(resolution.names());
        added = resolution.addedFacts();
      } catch (InputException e) {
        Answer limit = limitAnswer(e, call);
        if (limit != null) {
          return limit;
        }
        return Answer.invalid(diagnostics.with(e));
      }
    } else {
      domain = domains.get(0);
      plain = problem;
      ModelChecker checker = ModelChecker.create(CheckSettings.LENIENT);
      try {
        checker.check(domain, diagnostics);
        checker.check(problem, domain, diagnostics);
        names = names(problem, domain, diagnostics);
      } catch (InputException e) {
        return Answer.invalid(diagnostics.with(e));
      }
      if (diagnostics.hasErrors()) {
        return Answer.invalid(diagnostics.errors());
      }
    }
    long resolveNanos = System.nanoTime() - resolveStart;
    metrics.reasoning(resolveNanos);
    if (call.cancelled()) {
      return cancelled();
    }
    if (call.expired()) {
      return timeLimit("the limit of " + seconds(call.limit()) + " s passed while resolving", resolveNanos, 0, start);
    }
    planner = planner(request, call, diagnostics);
    long planStart = System.nanoTime();
    PlanningResult result;
    try {
      Planner chosen = planner;
      Domain d = domain;
      Problem p = plain;
      result = call.interruptibly(() -> chosen.plan(d, p));
    } catch (UnsupportedFeatureException e) {
      return Answer.invalid(List.of(Diagnostic.error(at("problem"), "plan-unsupported", e.getMessage(),
          PlannerRegistry.find(request.planner()).map(pr -> pr.refusalHint(e)).orElse(""))));
    } catch (PlanningException e) {
      if (call.cancelled()) {
        return cancelled();
      }
      return Answer.error(500, "error", "planner-failed", e.getMessage());
    }
    long planNanos = System.nanoTime() - planStart;
    metrics.planning(planNanos);
    if (call.cancelled()) {
      return cancelled();
    }
    JsonObjectBuilder body = Jsons.object();
    if (result instanceof PlanningResult.NoPlan noPlan) {
      body.add("status", switch (noPlan.reason()) {
        case UNSOLVABLE -> "unsolvable";
        case TIME_LIMIT -> "time-limit";
        case MEMORY_LIMIT -> "memory-limit";
        case INCOMPLETE -> "incomplete";
      });
      body.add("reason", noPlan.explanation());
      JsonArrayBuilder goals = Jsons.array();
      noPlan.unreachableGoals().forEach(goals::add);
      body.add("unreachable_goals", goals);
    } else {
      Plan plan = ((PlanningResult.Solved) result).plan();
      metrics.planFound();
      body.add("status", "solved");
      body.add("plan", render(LinkedPlan.of(plan, names), request.format(), domain, plain, planner.name()));
    }
    body.add("selection", Jsons.object().add("skills", selection)
        .add("domains", Jsons.array(domains.stream().map(Domain::name).toList())));
    body.add("added_facts", addedFacts(added));
    body.add("metrics", metrics(resolveNanos, planNanos, start, result));
    body.add("warnings", Diagnostics.toJson(diagnostics.warnings()));
    return new Answer(200, body.build());
  }

  /**
   * The built-in planners of {@link #OFFERED}, and those the server's class path provides
   * ({@link java.util.ServiceLoader}): installed by the operator, so a request may choose them by name. The
   * built-in {@code command} planner, which would run a request's command line, never is.
   */
  static boolean offered(String name) {
    return OFFERED.contains(name) || !PlannerRegistry.builtInNames().contains(name.toLowerCase(java.util.Locale.ROOT))
        && PlannerRegistry.find(name).isPresent();
  }

  /** The planner the request asks for, with what is left of its limit; null (a diagnostic) when refused. */
  private Planner planner(PlanRequest request, Call call, Diagnostics diagnostics) {
    if (!offered(request.planner())) {
      diagnostics.report(Diagnostic.error(at("request"), "bad-planner",
          "unknown planner '" + request.planner() + "'", "use " + String.join(", ", OFFERED) + " (GET /planners)"));
      return null;
    }
    PlannerProvider provider = PlannerRegistry.find(request.planner()).orElseThrow();
    PlannerRequest.Builder b = PlannerRequest.builder().timeout(call.remaining()).optimal(request.optimal())
        .maxMemory(plannerMemory).cancelled(call::cancelled);
    if (provider.options().contains(PlannerOption.SEARCH)) {
      SearchAlgorithm algorithm = request.optimal() ? SearchAlgorithm.ASTAR : PlannerSettings.DEFAULT_SEARCH;
      if (request.search() != null) {
        algorithm = switch (request.search()) {
          case "greedy" -> SearchAlgorithm.GREEDY;
          case "lama" -> SearchAlgorithm.LAMA;
          case "wastar" -> SearchAlgorithm.WEIGHTED_ASTAR;
          case "astar" -> SearchAlgorithm.ASTAR;
          default -> null;
        };
        if (algorithm == null) {
          diagnostics.report(Diagnostic.error(at("request"), "bad-search", "unknown search '" + request.search() + "'",
              "use lama, greedy, wastar or astar"));
          return null;
        }
      }
      b.search(algorithm);
    } else if (request.search() != null) {
      diagnostics.report(Diagnostic.error(at("request"), "bad-planner-option",
          "search is an option of the embedded planner", "drop search"));
      return null;
    }
    try {
      return provider.create(b.build());
    } catch (IllegalArgumentException e) {
      diagnostics.report(Diagnostic.error(at("request"), "bad-planner-option", e.getMessage(), ""));
      return null;
    }
  }

  /** A timeout or cancellation of the resolution as its outcome; null for other errors. */
  private static Answer limitAnswer(InputException e, Call call) {
    for (Diagnostic d : e.diagnostics()) {
      switch (d.code()) {
        case "resolve-cancelled":
          return call.cancelled() ? cancelled() : timeLimit(d.message(), 0, 0, 0);
        case "resolve-timeout", "reasoning-timeout", "cp-timeout":
          return timeLimit(d.message(), 0, 0, 0);
        default:
          break;
      }
    }
    return null;
  }

  static Answer timeLimit(String reason, long resolveNanos, long planNanos, long start) {
    return new Answer(200, Jsons.object().add("status", "time-limit").add("reason", reason)
        .add("metrics", Jsons.object().add("resolve_ms", ms(resolveNanos)).add("plan_ms", ms(planNanos))
            .add("total_ms", start == 0 ? 0 : ms(System.nanoTime() - start)))
        .add("warnings", Jsons.array()).build());
  }

  static Answer cancelled() {
    return new Answer(200, Jsons.object().add("status", "cancelled")
        .add("reason", "the request was cancelled").build());
  }

  private static jakarta.json.JsonValue render(LinkedPlan plan, String format, Domain domain, Problem problem,
      String planner) {
    if (format.equals("text")) {
      return Jsons.string(PlanText.write(plan.plan()));
    }
    StringWriter w = new StringWriter();
    PlanDocuments.Header header = new PlanDocuments.Header(domain.name(), problem.name(), planner);
    if (format.equals("json")) {
      PlanDocuments.writeJson(plan, header, w);
    } else {
      PlanDocuments.writeJsonLd(plan, header, w);
    }
    try (var reader = Jsons.reader(new StringReader(w.toString()))) {
      return reader.readValue();
    }
  }

  private static JsonArrayBuilder addedFacts(List<AddedFact> facts) {
    JsonArrayBuilder a = Jsons.array();
    for (AddedFact f : facts) {
      JsonObjectBuilder o = Jsons.object().add("fact", atom(f.atom()))
          .add("predicate", f.predicateIri() == null ? "" : f.predicateIri())
          .add("arguments", Jsons.array(f.argumentIris()))
          .add("provenance", f.provenance() == null ? "" : f.provenance().describe())
          .add("dynamic", f.dynamic());
      a.add(o);
    }
    return a;
  }

  private static String atom(Atom atom) {
    StringBuilder sb = new StringBuilder("(").append(atom.predicate());
    for (Term t : atom.arguments()) {
      String name = t instanceof ObjectName o ? o.name() : t instanceof Variable v ? "?" + v.name() : t.toString();
      sb.append(' ').append(name);
    }
    return sb.append(')').toString();
  }

  private static JsonObjectBuilder metrics(long resolveNanos, long planNanos, long start, PlanningResult result) {
    var s = result.statistics();
    return Jsons.object().add("resolve_ms", ms(resolveNanos)).add("plan_ms", ms(planNanos))
        .add("total_ms", ms(System.nanoTime() - start)).add("expanded", s.expanded()).add("evaluated", s.evaluated())
        .add("generated", s.generated()).add("ground_actions", s.groundActions());
  }

  /** The IRIs of a checked (not resolved) problem's names, as the CLI gives them. */
  private static List<LinkedNames> names(Problem problem, Domain domain, Diagnostics diagnostics) {
    if (problem.context() == null && domain.context() == null) {
      return List.of();
    }
    return List.of(ContextResolver.create().resolve(problem, domain, diagnostics));
  }

  private static org.pddls.core.model.SourceSpan at(String source) {
    return new org.pddls.core.model.SourceSpan(source, 0, 0, 0, 0);
  }

  static double ms(long nanos) {
    return Math.round(nanos / 1e4) / 100.0;
  }

  private static String seconds(Duration d) {
    return String.valueOf(d.toMillis() / 1000.0);
  }
}
