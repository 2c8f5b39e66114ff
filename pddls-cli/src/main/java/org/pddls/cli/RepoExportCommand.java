package org.pddls.cli;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.pddls.repository.SkillRepository;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** {@code pddls repo export --repo R --out DIR}. */
@Command(name = "export", mixinStandardHelpOptions = true,
    description = {"Write every domain back under the file name it was added with, byte-identical to what was"
        + " added, and each knowledge graph as Turtle, into DIR (each file complete or not at all)."},
    footerHeading = "%nExample:%n", footer = {"  pddls repo export --repo skills/ --out exported/"})
final class RepoExportCommand extends RepoSubcommand {

  @Option(names = "--out", paramLabel = "DIR", required = true, description = "The folder to write into (created if needed).")
  Path outDir;

  @Override
  protected int run(SkillRepository repo, Reporter reporter) {
    if (Files.exists(outDir) && !Files.isDirectory(outDir)) {
      reporter.error(outDir.toString(), "out-not-a-folder", "exists and is not a folder", "give a folder for --out");
      return ExitCodes.BAD_INPUT;
    }
    try {
      List<Path> written = repo.export(outDir);
      err().println("pddls repo export: " + written.size() + " file" + (written.size() == 1 ? "" : "s") + " in " + outDir);
      return ExitCodes.OK;
    } catch (IOException e) {
      reporter.error(outDir.toString(), "cannot-write", "cannot write: " + e.getMessage(), "check the folder");
      return ExitCodes.BAD_INPUT;
    }
  }
}
