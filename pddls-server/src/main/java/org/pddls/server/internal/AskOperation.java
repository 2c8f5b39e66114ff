package org.pddls.server.internal;

import jakarta.json.JsonArray;
import jakarta.json.JsonArrayBuilder;
import jakarta.json.JsonObject;
import jakarta.json.JsonString;
import jakarta.json.JsonValue;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.pddls.core.diag.CallDeadline;
import org.pddls.core.diag.Deadline;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.parser.PddlParser;
import org.pddls.jena.context.ContextResolver;
import org.pddls.jena.context.LinkedNames;
import org.pddls.reasoning.ReasoningRequest;
import org.pddls.reasoning.ReasoningResult;
import org.pddls.reasoning.ask.LiteralAnswer;
import org.pddls.reasoning.ask.LiteralQuestion;
import org.pddls.reasoning.ask.LiteralQuestions;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.KnowledgeFormat;

/**
 * {@code POST /ask}: {@code pddls ask} with JSON in and out, on the worker's warm knowledge. The body is
 * {@code {"literals": [...], "domain", "problem", "knowledge": [{"format", "text"}]}}; each literal is answered
 * {@code entailed}, {@code contradicted} or {@code not-entailed} with its reason, exactly as the command's
 * lines say; bad input is 422 with the command's diagnostics, named by the part of the body they are in
 * ({@code literals[0]}, {@code domain}, {@code problem}, {@code knowledge[1]}).
 */
final class AskOperation {

  Answer run(JsonObject body, Warm warm, Call call) {
    List<String> literals = literals(body);
    String domainText = PlanRequest.text(body, "domain", false);
    String problemText = PlanRequest.text(body, "problem", false);
    List<PlanRequest.Knowledge> knowledge = PlanRequest.knowledge(body);
    Diagnostics diagnostics = new Diagnostics();
    PddlParser parser = PddlParser.create();
    Domain domain = null;
    Problem problem = null;
    try {
      domain = domainText == null ? null : parser.parseDomain(domainText, "domain", diagnostics);
      problem = problemText == null ? null : parser.parseProblem(problemText, "problem", diagnostics);
    } catch (InputException e) {
      return Answer.invalid(diagnostics.with(e));
    }
    if (problem != null && domain == null) {
      diagnostics.report(Diagnostic.error(new SourceSpan("problem", 0, 0, 0, 0), "domain-not-given",
          "a problem's names need its domain", "add \"domain\""));
    }
    if (diagnostics.hasErrors()) {
      return Answer.invalid(diagnostics.errors());
    }
    LinkedNames names = domain == null ? LinkedNames.of(Map.of())
        : problem == null ? ContextResolver.create().resolve(domain, diagnostics)
            : ContextResolver.create().resolve(problem, domain, diagnostics);
    List<LiteralQuestion> questions = new ArrayList<>();
    for (int i = 0; i < literals.size(); i++) {
      LiteralQuestions.parse(literals.get(i), "literals[" + i + "]", domain, problem, names, diagnostics)
          .ifPresent(questions::add);
    }
    ReasoningRequest.Builder request = LiteralQuestions.request(questions, domain, problem, names, "problem");
    for (int i = 0; i < knowledge.size(); i++) {
      PlanRequest.Knowledge k = knowledge.get(i);
      String name = "knowledge[" + i + "]";
      try {
        KnowledgeFormat format = k.format() == null ? null
            : KnowledgeFormat.byExtension("x." + k.format()).orElse(null);
        request.assertGraph(name, KnowledgeBase.builder().add(name, k.text(), format, null)
            .build(diagnostics).graph());
      } catch (InputException e) {
        diagnostics.with(e);
      }
    }
    if (diagnostics.hasErrors()) {
      return Answer.invalid(diagnostics.errors());
    }
    ReasoningResult result;
    try {
      ReasoningRequest built = request.build();
      result = CallDeadline.within(Deadline.after(call.remaining()), () -> warm.asker().reason(built, diagnostics));
    } catch (InputException e) {
      return Answer.invalid(diagnostics.with(e));
    }
    JsonArrayBuilder answers = Jsons.array();
    for (LiteralQuestion q : questions) {
      LiteralAnswer a = LiteralQuestions.answer(q, result);
      answers.add(Jsons.object().add("literal", q.text()).add("answer", a.word())
          .add("reason", a.reason()).add("line", a.line()));
    }
    return new Answer(200, Jsons.object().add("status", "answered").add("answers", answers)
        .add("warnings", Diagnostics.toJson(diagnostics.warnings())).build());
  }

  private static List<String> literals(JsonObject body) {
    JsonValue v = body.get("literals");
    if (!(v instanceof JsonArray a) || a.isEmpty()) {
      throw new PlanRequest.BadRequest("missing-field", "the body needs \"literals\": a list of ground literals,"
          + " e.g. [\"(on a b)\", \"(not (on a b))\"]");
    }
    List<String> out = new ArrayList<>();
    for (JsonValue item : a) {
      if (!(item instanceof JsonString s)) {
        throw new PlanRequest.BadRequest("bad-field", "\"literals\" must be a list of strings");
      }
      out.add(s.getString());
    }
    return out;
  }
}
