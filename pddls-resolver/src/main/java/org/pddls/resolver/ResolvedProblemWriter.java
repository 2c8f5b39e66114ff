package org.pddls.resolver;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.pddls.core.model.InitElement;
import org.pddls.core.model.Problem;
import org.pddls.core.write.PddlWriter;
import org.pddls.core.write.WriterSettings;

/**
 * Writes the resolved problem as plain PDDL with its added facts grouped under a comment naming their
 * origin, e.g. {@code ; added by rule uri:cril/action/insertable sparql #1 (static: ...)}. The canonical
 * {@link PddlWriter} writes no comments, so the problem is written by it (every fact laid out by the
 * canonical writer, added facts already in group order) and the comments are inserted afterwards, each on
 * a line of its own right before the first fact of its group. Finding a fact's start needs only parentheses:
 * PDDL names and numbers contain none, and the canonical writer writes no strings or comments.
 */
public final class ResolvedProblemWriter {

  private final PddlWriter writer;
  private final String indent;

  private ResolvedProblemWriter(WriterSettings settings) {
    this.writer = PddlWriter.create(settings);
    this.indent = " ".repeat(Math.max(0, settings.indent()));
  }

  /** Plain PDDL, 2 spaces per level. */
  public static ResolvedProblemWriter create() {
    return new ResolvedProblemWriter(WriterSettings.PLAIN_PDDL);
  }

  public static ResolvedProblemWriter create(WriterSettings settings) {
    return new ResolvedProblemWriter(settings);
  }

  /** One group of added facts: the comment line above them and the facts, in the resolution's order. */
  private record Group(String comment, List<InitElement> facts) {}

  /**
   * The problem exactly as {@link #write} writes it: the problem's own facts first, then the added ones
   * grouped by origin (groups in order of their first fact, facts in the resolution's order within).
   * Parsing the written text gives this problem back.
   */
  public static Problem groupedProblem(Resolution resolution) {
    return groupedProblem(resolution, groups(resolution));
  }

  private static Problem groupedProblem(Resolution resolution, List<Group> groups) {
    List<InitElement> init = new ArrayList<>(ownFacts(resolution));
    groups.forEach(g -> init.addAll(g.facts()));
    return resolution.problem().toBuilder().init(init).build();
  }

  public String write(Resolution resolution) {
    StringBuilder sb = new StringBuilder();
    write(resolution, sb);
    return sb.toString();
  }

  /**
   * Writes the resolved problem, ending with a newline.
   *
   * @throws UncheckedIOException when {@code out} fails
   */
  public void write(Resolution resolution, Appendable out) {
    List<Group> groups = groups(resolution);
    String text = writer.write(groupedProblem(resolution, groups));
    // Index (in :init) of the first fact of each group -> its comment.
    Map<Integer, String> comments = new LinkedHashMap<>();
    int index = ownFacts(resolution).size();
    for (Group g : groups) {
      comments.put(index, g.comment());
      index += g.facts().size();
    }
    try {
      insertComments(text, comments, out);
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
  }

  private void insertComments(String text, Map<Integer, String> comments, Appendable out) throws IOException {
    String section = "\n" + indent + "(:init";
    int start = text.indexOf(section);
    if (start < 0 || comments.isEmpty()) {
      out.append(text);
      return;
    }
    int from = start + section.length();
    out.append(text, 0, from);
    int depth = 1;
    int element = 0;
    int copied = from;
    for (int i = from; i < text.length() && depth > 0; i++) {
      char c = text.charAt(i);
      if (c == '(') {
        if (depth == 1) {
          String comment = comments.get(element++);
          if (comment != null) {
            out.append(text, copied, i).append("; ").append(comment).append('\n').append(indent).append(indent);
            copied = i;
          }
        }
        depth++;
      } else if (c == ')') {
        depth--;
      }
    }
    out.append(text, copied, text.length());
  }

  private static List<InitElement> ownFacts(Resolution resolution) {
    List<InitElement> init = resolution.problem().init();
    // Resolution's contract: the added facts come last in problem().init().
    return init.subList(0, Math.max(0, init.size() - resolution.addedFacts().size()));
  }

  private static List<Group> groups(Resolution resolution) {
    Map<String, List<InitElement>> byComment = new LinkedHashMap<>();
    // Facts of one rule share their provenance, dynamic flag and predicate: the comment is made once per
    // such kind, not once per fact (177,665 facts at N = 1000).
    Map<List<Object>, String> comments = new java.util.HashMap<>();
    for (AddedFact f : resolution.addedFacts()) {
      String comment = comments.computeIfAbsent(
          java.util.Arrays.asList(f.provenance(), f.dynamic(), f.atom().predicate()), k -> comment(f));
      byComment.computeIfAbsent(comment, k -> new ArrayList<>()).add(f.atom());
    }
    List<Group> groups = new ArrayList<>();
    byComment.forEach((comment, facts) -> groups.add(new Group(comment, facts)));
    return groups;
  }

  private static final java.util.regex.Pattern LINE_BREAKS = java.util.regex.Pattern.compile("[\\r\\n]+");

  /** One line: a comment must not end before its text does. */
  private static String comment(AddedFact f) {
    String origin = LINE_BREAKS.matcher(ResolutionReport.origin(f.provenance())).replaceAll(" ");
    return origin + (f.dynamic()
        ? " (dynamic: actions change " + f.atom().predicate() + ", initial state only)"
        : " (static: no action changes " + f.atom().predicate() + ")");
  }
}
