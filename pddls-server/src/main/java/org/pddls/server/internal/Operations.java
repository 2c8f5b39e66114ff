package org.pddls.server.internal;

import jakarta.json.JsonArrayBuilder;
import jakarta.json.JsonObject;
import java.util.ArrayList;
import java.util.List;
import org.pddls.core.check.CheckSettings;
import org.pddls.core.check.ModelChecker;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.parser.PddlParser;
import org.pddls.core.plan.Plan;
import org.pddls.core.plan.PlanText;
import org.pddls.core.write.PddlWriter;
import org.pddls.core.write.WriterSettings;
import org.pddls.planner.UnsupportedFeatureException;
import org.pddls.planner.validate.PlanValidator;
import org.pddls.planner.validate.ValidationFailure;
import org.pddls.planner.validate.ValidationReport;
import org.pddls.resolver.CallContext;
import org.pddls.resolver.FilledType;
import org.pddls.resolver.Resolution;
import org.pddls.resolver.ResolvedProblemWriter;

/**
 * {@code POST /resolve}, {@code POST /validate} and {@code POST /ask}: the CLI's commands with JSON
 * in and out, on a worker's warm resolver; {@code POST /ask} is {@link AskOperation}.
 */
final class Operations {

  private final ParseCache parseCache = new ParseCache(16);

  Answer run(String endpoint, JsonObject body, Warm warm, Call call) {
    try {
      return switch (endpoint) {
        case "/resolve" -> resolve(body, warm, call);
        case "/validate" -> validate(body);
        case "/ask" -> new AskOperation().run(body, warm, call);
        default -> throw new IllegalArgumentException("no operation " + endpoint);
      };
    } catch (PlanRequest.BadRequest e) {
      return e.answer();
    }
  }

  /** {@code {"domain" | "domains", "problem", "knowledge"}} → the plain PDDL and the resolution report. */
  private Answer resolve(JsonObject body, Warm warm, Call call) {
    JsonObject asPlan = body.containsKey("domain") && !body.containsKey("domains")
        ? Jsons.object(body).add("domains", Jsons.array().add(body.getString("domain", "")))
            .build()
        : body;
    PlanRequest request = PlanRequest.read(asPlan, call.limit(), call.limit());
    Diagnostics diagnostics = new Diagnostics();
    ParsedRequest parsed = ParsedRequest.of(request, diagnostics, parseCache);
    Problem problem = parsed.problem();
    List<Domain> domains = new ArrayList<>(parsed.domains());
    CallContext.Builder context = CallContext.builder().timeout(call.remaining())
        .cancelled(() -> call.cancelled() || call.expired());
    for (int i = 0; i < request.knowledge().size(); i++) {
      PlanRequest.Knowledge k = request.knowledge().get(i);
      try {
        context.scene("knowledge[" + i + "]", k.text(), k.format() == null ? null
            : org.pddls.reasoning.kb.KnowledgeFormat.byExtension("x." + k.format()).orElse(null));
      } catch (InputException e) {
        diagnostics.with(e);
      }
    }
    if (domains.isEmpty() && !diagnostics.hasErrors()) {
      diagnostics.report(Diagnostic.error(SourceSpan.NONE, "missing-field", "the body needs \"domain\"", ""));
    }
    if (diagnostics.hasErrors()) {
      return Answer.invalid(diagnostics.errors());
    }
    Resolution resolution;
    try {
      resolution = warm.resolver().resolve(domains, problem, context.build(), diagnostics);
    } catch (InputException e) {
      return Answer.invalid(diagnostics.with(e));
    }
    JsonArrayBuilder facts = Jsons.array();
    resolution.addedFacts().forEach(f -> facts.add(Jsons.object()
        .add("predicate", f.predicateIri() == null ? "" : f.predicateIri())
        .add("arguments", Jsons.array(f.argumentIris()))
        .add("provenance", f.provenance() == null ? "" : f.provenance().describe()).add("dynamic", f.dynamic())));
    JsonArrayBuilder types = Jsons.array();
    for (FilledType t : resolution.filledTypes()) {
      types.add(Jsons.object().add("object", t.object()).add("type", t.type())
          .add("provenance", t.provenance() == null ? "" : t.provenance().describe()));
    }
    return new Answer(200, Jsons.object().add("status", "resolved")
        .add("domain", PddlWriter.create(WriterSettings.PLAIN_PDDL).write(resolution.domain()))
        .add("problem", ResolvedProblemWriter.create().write(resolution))
        .add("added_facts", facts).add("filled_types", types)
        .add("warnings", Diagnostics.toJson(diagnostics.warnings())).build());
  }

  /** {@code {"domain", "problem", "plan"}} (plain PDDL and an IPC plan) → valid, or the failing step. */
  private Answer validate(JsonObject body) {
    String domainText = PlanRequest.text(body, "domain", true);
    String problemText = PlanRequest.text(body, "problem", true);
    String planText = PlanRequest.text(body, "plan", true);
    Diagnostics diagnostics = new Diagnostics();
    PddlParser parser = PddlParser.create();
    Domain domain;
    Problem problem;
    Plan plan;
    try {
      domain = parser.parseDomain(domainText, "domain", diagnostics);
      problem = parser.parseProblem(problemText, "problem", diagnostics);
      ModelChecker checker = ModelChecker.create(CheckSettings.LENIENT);
      checker.check(domain, diagnostics);
      checker.check(problem, domain, diagnostics);
      plan = PlanText.parse(planText, "plan");
    } catch (InputException e) {
      return Answer.invalid(diagnostics.with(e));
    }
    if (diagnostics.hasErrors()) {
      return Answer.invalid(diagnostics.errors());
    }
    ValidationReport report;
    try {
      report = PlanValidator.create().validate(domain, problem, plan);
    } catch (UnsupportedFeatureException e) {
      return Answer.invalid(List.of(Diagnostic.error(SourceSpan.at("domain", 0, 0), "validate-unsupported",
          e.getMessage(), "validate temporal plans with VAL")));
    }
    if (report.valid()) {
      return new Answer(200, Jsons.object().add("status", "valid").add("message", report.describe())
          .build());
    }
    ValidationFailure failure = report.failure().orElseThrow();
    int[] lines = PlanText.stepLines(planText);
    int step = failure.stepNumber();
    SourceSpan at = step >= 1 && step <= lines.length ? SourceSpan.at("plan", lines[step - 1], 1)
        : new SourceSpan("plan", 0, 0, 0, 0);
    return Answer.invalid(List.of(Diagnostic.error(at, "plan-invalid", failure.describe(), "")));
  }
}
