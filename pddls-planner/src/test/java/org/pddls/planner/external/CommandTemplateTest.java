package org.pddls.planner.external;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;

class CommandTemplateTest {

  /** Each case: the template line, then its words joined with '|'. */
  @ParameterizedTest(name = "{0}")
  @CsvSource(delimiter = '#', quoteCharacter = '`', value = {
      "ff -o {domain} -f {problem}                 # ff|-o|{domain}|-f|{problem}",
      "  ff   -o\t{domain}  -f {problem}  # ff|-o|{domain}|-f|{problem}",
      "'my planner' {domain} {problem}             # my planner|{domain}|{problem}",
      "\"my planner\" {domain} {problem}           # my planner|{domain}|{problem}",
      "my\\ planner {domain} {problem}             # my planner|{domain}|{problem}",
      "p --plan={plan} {domain} {problem}          # p|--plan={plan}|{domain}|{problem}",
      "p --search 'astar(lmcut())' {domain} {problem} # p|--search|astar(lmcut())|{domain}|{problem}",
      "p \"say \\\"hi\\\"\" {domain} {problem}     # p|say \"hi\"|{domain}|{problem}",
      "p 'a\"b' {domain} {problem}                 # p|a\"b|{domain}|{problem}",
      "p \"a'b\" {domain} {problem}                # p|a'b|{domain}|{problem}",
      "p '' {domain} {problem}                     # p||{domain}|{problem}",
      "p x'y'\"z\" {domain} {problem}              # p|xyz|{domain}|{problem}",
      "p $HOME;rm * > x {domain} {problem}         # p|$HOME;rm|*|>|x|{domain}|{problem}",
      "p \"\\n\" {domain} {problem}                # p|\\n|{domain}|{problem}",
  })
  void splitsLikeAShellWithoutOne(String line, String words) {
    List<String> expected = List.of(words.strip().split("\\|", -1));
    assertEquals(expected, CommandTemplate.parse(line.strip()).words());
  }

  @ParameterizedTest(name = "[{index}] \"{0}\"")
  @ValueSource(strings = {
      "",
      "   ",
      "p 'unterminated {domain} {problem}",
      "p \"unterminated {domain} {problem}",
      "p {domain} {problem} \\",
      "p {problem}",
      "p {domain}",
      "'' {domain} {problem}",
  })
  void rejectsBadTemplates(String line) {
    assertThrows(IllegalArgumentException.class, () -> CommandTemplate.parse(line));
  }

  @Test
  void expandsPlaceholdersToAbsolutePathsInsideWords() {
    CommandTemplate template = CommandTemplate.parse("p --out={plan} {domain} {problem} {domain}");
    List<String> command = template.expand(Path.of("/t/d.pddl"), Path.of("/t/p.pddl"), Path.of("/t/plan"));
    assertEquals(List.of("p", "--out=/t/plan", "/t/d.pddl", "/t/p.pddl", "/t/d.pddl"), command);
  }

  @Test
  void knowsWhereThePlanGoes() {
    assertTrue(CommandTemplate.parse("p {domain} {problem} {plan}").writesPlanFile());
    assertFalse(CommandTemplate.parse("p {domain} {problem}").writesPlanFile());
  }

  @Test
  void printsBackAsALineThatParsesToTheSameWords() {
    CommandTemplate template = CommandTemplate.of(List.of("my planner", "it's", "", "{domain}", "{problem}"));
    assertEquals(template, CommandTemplate.parse(template.toString()));
  }
}
