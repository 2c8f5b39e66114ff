package org.pddls.cli;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Pattern;
import org.pddls.reasoning.kb.KnowledgeFormat;

/**
 * Guesses from the command line whether the knowledge will need HermiT, so that {@link StartupPreload} starts
 * the OWL API and HermiT only then, and the launcher starts with the class cache that holds them ({@link
 * ClassCache#family}): a {@code --kb} file in an OWL syntax, or whose first megabyte names an OWL
 * construct outside the structural fragment (class expressions other than {@code owl:hasValue} and {@code
 * owl:hasSelf} restrictions, characteristics other than functional, transitive and symmetric, keys, {@code
 * owl:sameAs}, negative assertions). A hint only: the reasoner itself decides which path runs, a wrong guess costs a
 * preload that was not needed or one that was missed, never an answer.
 */
final class OwlNeedHint {

  private static final int PREFIX = 1 << 20;
  /**
   * The constructs, as a POSIX extended regular expression that Java reads alike: the launcher ({@code
   * src/main/dist/pddls}) greps the same text to pick its class cache ({@code OwlNeedHintTest} holds them equal).
   */
  static final String CONSTRUCTS_ERE = "[:#](someValuesFrom|allValuesFrom|[A-Za-z]*[cC]ardinality|unionOf|"
      + "intersectionOf|complementOf|oneOf|onClass|onDataRange|withRestrictions|AllDisjoint[A-Za-z]*|"
      + "disjointUnionOf|propertyDisjointWith|hasKey|sameAs|differentFrom|AllDifferent|ReflexiveProperty|"
      + "IrreflexiveProperty|AsymmetricProperty|InverseFunctionalProperty|NegativePropertyAssertion|"
      + "bottomObjectProperty|topDataProperty|bottomDataProperty|Nothing)([^A-Za-z0-9_]|$)";

  private static final Pattern CONSTRUCTS = Pattern.compile(CONSTRUCTS_ERE, Pattern.MULTILINE);

  private OwlNeedHint() {}

  /** Whether the {@code --kb} files of {@code args} look like they need HermiT (true when unsure). */
  static boolean needsOwl(String[] args) {
    List<Path> files = knowledgeFiles(args);
    for (Path f : files) {
      if (needsOwl(f)) {
        return true;
      }
    }
    return false;
  }

  static List<Path> knowledgeFiles(String[] args) {
    List<Path> out = new ArrayList<>();
    for (int i = 0; i < args.length; i++) {
      String value = null;
      if (args[i].equals("--kb") && i + 1 < args.length) {
        value = args[++i];
      } else if (args[i].startsWith("--kb=")) {
        value = args[i].substring("--kb=".length());
      }
      if (value != null) {
        for (String v : value.split(",")) {
          if (!v.isBlank()) {
            out.add(Path.of(v.strip()));
          }
        }
      }
    }
    return out;
  }

  static boolean needsOwl(Path file) {
    // Jena reads the RDF syntaxes and the structural path may take them; the OWL API reads the others,
    // and an extension naming no syntax (.owl) is decided by content, so both are HermiT's likely.
    String name = file.getFileName() == null ? "" : file.getFileName().toString();
    if (KnowledgeFormat.byExtension(name).map(KnowledgeFormat::readByOwlApi).orElse(true)) {
      return true;
    }
    try (InputStream in = Files.newInputStream(file)) {
      String text = new String(in.readNBytes(PREFIX), StandardCharsets.UTF_8);
      return CONSTRUCTS.matcher(text).find();
    } catch (IOException | RuntimeException e) {
      return true;
    }
  }
}
