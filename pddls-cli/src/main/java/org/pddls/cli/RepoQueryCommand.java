package org.pddls.cli;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.apache.jena.graph.Node;
import org.apache.jena.query.ResultSet;
import org.apache.jena.query.ResultSetFormatter;
import org.apache.jena.riot.RDFDataMgr;
import org.apache.jena.riot.RDFFormat;
import org.apache.jena.sparql.core.Var;
import org.apache.jena.sparql.engine.binding.Binding;
import org.apache.jena.sparql.engine.binding.BindingBuilder;
import org.apache.jena.sparql.exec.RowSetStream;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.InputException;
import org.pddls.repository.QueryResult;
import org.pddls.repository.SkillRepository;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code pddls repo query --repo R (QUERY | @FILE) [--format text|json|csv|tsv]}: read-only SPARQL. */
@Command(name = "query", mixinStandardHelpOptions = true,
    description = {
      "Run one read-only SPARQL query (SELECT, ASK, CONSTRUCT, DESCRIBE) over the repository's named graphs"
          + " (the catalog is <urn:pddls:repository:catalog>).",
      "An update is refused without being executed (exit 2); so is SERVICE. Rows beyond --max-results are"
          + " dropped with a warning.",
      "Formats: SELECT and ASK as a text table, SPARQL JSON, CSV or TSV; CONSTRUCT and DESCRIBE as Turtle"
          + " (text), JSON-LD (json) or N-Triples (csv, tsv)."
    },
    footerHeading = "%nExamples:%n",
    footer = {
      "  pddls repo query --repo skills/ 'PREFIX pddls: <uri:pddls#> SELECT ?skill WHERE { GRAPH ?g {",
      "      ?e pddls:skillIri ?skill ; pddls:addsPredicate <http://example.org/cell#holding> } }'",
      "  pddls repo query --repo skills/ @skills-by-publisher.rq --format csv"
    })
final class RepoQueryCommand extends RepoSubcommand {

  @Parameters(paramLabel = "QUERY|@FILE", description = "The query, or @FILE to read it from FILE.")
  String query;

  @Option(names = "--format", paramLabel = "FORMAT", defaultValue = "text",
      description = "text, json, csv or tsv (default: ${DEFAULT-VALUE}).")
  String format;

  @Option(names = "--timeout", paramLabel = "SECONDS", defaultValue = "30",
      description = "Stop the query after this long (default: ${DEFAULT-VALUE}).")
  long timeoutSeconds;

  @Option(names = "--max-results", paramLabel = "N", defaultValue = "10000",
      description = "The most rows (or triples) printed (default: ${DEFAULT-VALUE}).")
  int maxResults;

  @Override
  protected int run(SkillRepository repo, Reporter reporter) {
    String chosen = format.toLowerCase(Locale.ROOT);
    if (!List.of("text", "json", "csv", "tsv").contains(chosen)) {
      reporter.error("--format", "bad-format", "unknown format '" + format + "'", "use text, json, csv or tsv");
      return ExitCodes.BAD_INPUT;
    }
    if (timeoutSeconds <= 0 || maxResults <= 0) {
      reporter.error("--timeout", "bad-limit", "--timeout and --max-results must be positive", "");
      return ExitCodes.BAD_INPUT;
    }
    String text = query;
    String source = "query";
    if (query.startsWith("@")) {
      Path file = Path.of(query.substring(1));
      source = file.toString();
      try {
        InputFiles.requireReadable(file);
        Diagnostic unfit = InputChecks.check(file, maxInputSize);
        if (unfit != null) {
          throw new InputException(unfit);
        }
        text = Files.readString(file, StandardCharsets.UTF_8);
      } catch (IOException e) {
        reporter.error(source, "cannot-read", "cannot read the file: " + e.getMessage(), "check the path");
        return ExitCodes.BAD_INPUT;
      }
    }
    QueryResult result = repo.query(text, timeoutSeconds * 1000, maxResults, source);
    ByteArrayOutputStream bytes = new ByteArrayOutputStream();
    switch (result.kind()) {
      case "SELECT" -> select(result, chosen, bytes);
      case "ASK" -> ask(result.ask(), chosen, bytes);
      default -> RDFDataMgr.write(bytes, result.graph(), switch (chosen) {
        case "json" -> RDFFormat.JSONLD11;
        case "csv", "tsv" -> RDFFormat.NTRIPLES;
        default -> RDFFormat.TURTLE_PRETTY;
      });
    }
    out().print(bytes.toString(StandardCharsets.UTF_8));
    if (result.truncated()) {
      reporter.warning(source, "repo-results-capped", "more than " + maxResults + " results; the rest were dropped",
          "raise --max-results or narrow the query");
    }
    return ExitCodes.OK;
  }

  private static void select(QueryResult result, String format, ByteArrayOutputStream out) {
    List<Var> vars = result.variables().stream().map(Var::alloc).toList();
    List<Binding> rows = new ArrayList<>();
    for (List<Node> row : result.rows()) {
      BindingBuilder b = BindingBuilder.create();
      for (int i = 0; i < vars.size(); i++) {
        if (row.get(i) != null) {
          b.add(vars.get(i), row.get(i));
        }
      }
      rows.add(b.build());
    }
    ResultSet rs = ResultSet.adapt(RowSetStream.create(vars, rows.iterator()));
    switch (format) {
      case "json" -> ResultSetFormatter.outputAsJSON(out, rs);
      case "csv" -> ResultSetFormatter.outputAsCSV(out, rs);
      case "tsv" -> ResultSetFormatter.outputAsTSV(out, rs);
      default -> ResultSetFormatter.out(out, rs);
    }
  }

  private static void ask(boolean answer, String format, ByteArrayOutputStream out) {
    switch (format) {
      case "json" -> ResultSetFormatter.outputAsJSON(out, answer);
      case "csv" -> ResultSetFormatter.outputAsCSV(out, answer);
      case "tsv" -> ResultSetFormatter.outputAsTSV(out, answer);
      default -> out.writeBytes((answer + "\n").getBytes(StandardCharsets.UTF_8));
    }
  }
}
