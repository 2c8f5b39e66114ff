package org.pddls.core.plan;

import java.util.ArrayList;
import java.util.List;
import java.util.OptionalDouble;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.model.PddlNames;
import org.pddls.core.model.SourceSpan;

/**
 * Reads and writes plans in the IPC plan format that VAL, Fast Downward and ENHSP share: one
 * {@code (action arg...)} per line, comments after {@code ;}, and a {@code ; cost = N} comment.
 *
 * <p>Read leniently, as VAL does: a step may carry a leading {@code N:} (step number or time) and a
 * trailing {@code [duration]}, both of which a sequential plan ignores; blank lines and comments are
 * skipped. Every malformed line is reported, with its line and column, before anything is returned.
 */
public final class PlanText {

  private static final Pattern COST = Pattern.compile("^;+\\s*cost\\s*=\\s*([-+]?[0-9.eE+-]+)");
  private static final Pattern PREFIX = Pattern.compile("^\\s*[-+]?[0-9.]+(?:[eE][-+]?[0-9]+)?\\s*:\\s*");
  private static final Pattern DURATION = Pattern.compile("\\s*\\[[^\\]]*\\]\\s*$");

  private PlanText() {}

  /**
   * The 1-based line of each step of well-formed plan text, in step order (so that a validator's "step 3"
   * can be reported at its line).
   */
  public static int[] stepLines(String text) {
    String[] lines = lines(text);
    int[] found = new int[lines.length];
    int count = 0;
    for (int index = 0; index < lines.length; index++) {
      if (!content(lines[index]).isBlank()) {
        found[count++] = index + 1;
      }
    }
    return java.util.Arrays.copyOf(found, count);
  }

  /** Parses plan text; {@code file} names the source in diagnostics. */
  public static Plan parse(String text, String file) {
    List<PlanStep> steps = new ArrayList<>();
    List<Diagnostic> errors = new ArrayList<>();
    OptionalDouble cost = OptionalDouble.empty();
    String[] lines = lines(text);
    for (int index = 0; index < lines.length; index++) {
      String line = lines[index];
      int lineNumber = index + 1;
      String trimmed = line.strip();
      if (trimmed.startsWith(";")) {
        Matcher matcher = COST.matcher(trimmed);
        if (matcher.find()) {
          try {
            cost = OptionalDouble.of(Double.parseDouble(matcher.group(1)));
          } catch (NumberFormatException e) {
            // A cost comment a planner wrote oddly is still a comment: the plan stands without it.
          }
        }
        continue;
      }
      String content = content(line);
      if (content.isBlank()) {
        continue;
      }
      PlanStep step = parseStep(content, file, lineNumber, errors);
      if (step != null) {
        steps.add(step);
      }
    }
    if (!errors.isEmpty()) {
      throw new PlanSyntaxException(errors);
    }
    return new Plan(steps, cost);
  }

  private static String[] lines(String text) {
    return text.split("\r\n|\r|\n", -1);
  }

  /** A line without its comment: what a step is read from (blank for comment and empty lines). */
  private static String content(String line) {
    int comment = line.indexOf(';');
    return comment >= 0 ? line.substring(0, comment) : line;
  }

  private static PlanStep parseStep(String content, String file, int line, List<Diagnostic> errors) {
    String body = content;
    int offset = 0;
    Matcher prefix = PREFIX.matcher(body);
    if (prefix.find()) {
      offset = prefix.end();
    }
    body = DURATION.matcher(body).replaceFirst("");
    int open = body.indexOf('(', offset);
    int close = body.lastIndexOf(')');
    if (open < 0 || close < open || !body.substring(offset, open).isBlank()
        || !body.substring(close + 1).isBlank()) {
      int column = firstNonBlank(content) + 1;
      errors.add(Diagnostic.error(SourceSpan.at(file, line, column), "plan-step",
          "expected a step '(action arg...)', found '" + content.strip() + "'",
          "write one ground action per line, e.g. (move a b); comments start with ';'"));
      return null;
    }
    String[] words = body.substring(open + 1, close).strip().split("\\s+");
    if (words.length == 0 || words[0].isEmpty()) {
      errors.add(Diagnostic.error(SourceSpan.at(file, line, open + 1), "plan-step",
          "a step names no action", "write the action's name after '('"));
      return null;
    }
    for (String word : words) {
      if (!PddlNames.isValid(word)) {
        int column = body.indexOf(word, open) + 1;
        errors.add(Diagnostic.error(SourceSpan.at(file, line, column), "plan-name",
            "'" + word + "' is not a PDDL name", "action and object names are letters, digits, '_', '-' and '.', as in the domain"));
        return null;
      }
    }
    List<String> arguments = List.of(words).subList(1, words.length);
    return new PlanStep(words[0], arguments);
  }

  private static int firstNonBlank(String text) {
    for (int i = 0; i < text.length(); i++) {
      if (!Character.isWhitespace(text.charAt(i))) {
        return i;
      }
    }
    return 0;
  }

  /** Writes the plan as IPC plan text, names as the domain spells them, with its cost. */
  public static String write(Plan plan) {
    StringBuilder text = new StringBuilder();
    for (PlanStep step : plan.steps()) {
      text.append(step).append('\n');
    }
    double cost = plan.cost().orElse(plan.length());
    text.append("; cost = ").append(formatNumber(cost))
        .append(plan.cost().isPresent() ? "" : " (unit cost)").append('\n');
    return text.toString();
  }

  /**
   * A cost or fluent value as plans and reports write it: whole numbers without a fraction ({@code 10},
   * not {@code 10.0}), other values as {@link Double#toString(double)}.
   */
  public static String formatNumber(double value) {
    return value == Math.rint(value) && Math.abs(value) < 1e15
        ? Long.toString((long) value)
        : Double.toString(value);
  }
}
