package org.pddls.core.conformance;

import java.io.IOException;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.MatchResult;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.pddls.core.testing.ExternalToolsRun;

/**
 * VAL's {@code Parser DOMAIN PROBLEM} and what it concluded. Its exit code is 0 whether or not the input is
 * valid; the verdict is the summary line {@code Errors: N, warnings: M} it prints once at the end (on
 * stdout, after the syntax tree), and each finding is a line {@code FILE: line: N: Error|Warning: TEXT}.
 */
final class ExternalToolsVal {

  private static final Pattern SUMMARY = Pattern.compile("(?m)^Errors: (\\d+), warnings: (\\d+)\\s*$");
  private static final Pattern FINDING = Pattern.compile("(?m)^.*?: line: \\d+: ((?:Error|Warning): .*?)\\s*$");

  /**
   * @param findings each finding without file and line ("Warning: Undeclared symbol: q"), so that the
   *     findings on an original and on its rewritten copy can be compared
   */
  record Verdict(int errors, int warnings, List<String> findings) {
    boolean accepted() {
      return errors == 0;
    }

    @Override
    public String toString() {
      return errors + " error(s), " + warnings + " warning(s)" + (findings.isEmpty() ? "" : " " + findings);
    }
  }

  private ExternalToolsVal() {}

  /**
   * Parses the pair in {@code workDir}. A run without a summary line (VAL crashed or hung) is an
   * {@link IllegalStateException} with the tail of its output: a broken tool is not a verdict.
   */
  static Verdict parse(Path parser, Path domain, Path problem, Path workDir, Duration timeout)
      throws IOException {
    ExternalToolsRun run =
        ExternalToolsRun.run(List.of(parser.toString(), domain.toString(), problem.toString()), workDir,
            timeout);
    String output = run.output();
    MatchResult summary = lastMatch(SUMMARY, output);
    if (run.timedOut() || summary == null) {
      throw new IllegalStateException(
          "VAL Parser gave no verdict on " + domain + " " + problem
              + (run.timedOut() ? " (killed after " + timeout.toSeconds() + " s)" : " (exit " + run.exitCode() + ")")
              + ":\n" + run.tail(10));
    }
    List<String> findings = new ArrayList<>();
    Matcher finding = FINDING.matcher(output);
    while (finding.find()) {
      findings.add(finding.group(1));
    }
    return new Verdict(
        Integer.parseInt(summary.group(1)), Integer.parseInt(summary.group(2)), List.copyOf(findings));
  }

  private static MatchResult lastMatch(Pattern pattern, String text) {
    Matcher m = pattern.matcher(text);
    MatchResult last = null;
    while (m.find()) {
      last = m.toMatchResult();
    }
    return last;
  }
}
