package org.pddls.planner.external;

import java.nio.file.Path;
import java.util.List;
import java.util.Objects;
import org.pddls.planner.external.internal.CommandLineTokenizer;

/**
 * A planner command line with placeholders, e.g. {@code ff -o {domain} -f {problem}} or
 * {@code ./plan {domain} {problem} {plan}}. {@code {domain}} and {@code {problem}} are required and
 * stand for the absolute paths of the plain PDDL files; {@code {plan}} stands for the file the planner
 * should write its plan to. Without {@code {plan}}, the plan is read from stdout (see
 * {@link CommandPlanner}). Placeholders are replaced wherever they occur, also inside a word
 * ({@code --plan={plan}}).
 *
 * <p>The line is split into words as a POSIX shell would (blanks, {@code '...'}, {@code "..."},
 * backslash), but no shell runs it: nothing is expanded, and there are no pipes or redirections. Wrap
 * the command in {@code sh -c '...'} if you need them. Immutable.
 */
public final class CommandTemplate {

  public static final String DOMAIN = "{domain}";
  public static final String PROBLEM = "{problem}";
  public static final String PLAN = "{plan}";

  private final List<String> words;

  private CommandTemplate(List<String> words) {
    if (words.isEmpty()) {
      throw new IllegalArgumentException("the planner command is empty");
    }
    if (words.get(0).isEmpty()) {
      throw new IllegalArgumentException("the planner command starts with an empty word");
    }
    for (String placeholder : List.of(DOMAIN, PROBLEM)) {
      if (words.stream().noneMatch(word -> word.contains(placeholder))) {
        throw new IllegalArgumentException("the planner command must contain " + placeholder + ": "
            + String.join(" ", words));
      }
    }
    this.words = words;
  }

  /**
   * Splits {@code line} into words.
   *
   * @throws IllegalArgumentException on an unterminated quote, or when {@code {domain}} or
   *     {@code {problem}} is missing
   */
  public static CommandTemplate parse(String line) {
    return new CommandTemplate(CommandLineTokenizer.tokenize(Objects.requireNonNull(line, "line")));
  }

  /** A template already split into words (nothing is split further). */
  public static CommandTemplate of(List<String> words) {
    for (String word : words) {
      Objects.requireNonNull(word, "a word of the command");
    }
    return new CommandTemplate(List.copyOf(words));
  }

  /** The words, placeholders unreplaced. */
  public List<String> words() {
    return words;
  }

  /** Whether the planner writes its plan to a file ({@code {plan}} occurs) rather than to stdout. */
  public boolean writesPlanFile() {
    return words.stream().anyMatch(word -> word.contains(PLAN));
  }

  /** The command to run, placeholders replaced by the absolute paths. */
  public List<String> expand(Path domain, Path problem, Path plan) {
    String domainPath = domain.toAbsolutePath().toString();
    String problemPath = problem.toAbsolutePath().toString();
    String planPath = plan.toAbsolutePath().toString();
    return words.stream()
        .map(word -> word.replace(DOMAIN, domainPath).replace(PROBLEM, problemPath).replace(PLAN, planPath))
        .toList();
  }

  @Override
  public boolean equals(Object other) {
    return other instanceof CommandTemplate template && template.words.equals(words);
  }

  @Override
  public int hashCode() {
    return words.hashCode();
  }

  @Override
  public String toString() {
    return String.join(" ", words.stream().map(CommandTemplate::quote).toList());
  }

  private static String quote(String word) {
    return !word.isEmpty() && word.chars().noneMatch(c -> Character.isWhitespace(c) || "'\"\\".indexOf(c) >= 0)
        ? word
        : "'" + word.replace("'", "'\\''") + "'";
  }
}
