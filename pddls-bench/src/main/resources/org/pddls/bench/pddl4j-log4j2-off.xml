<?xml version="1.0" encoding="UTF-8"?>
<!-- Replaces the log4j2.xml bundled in the PDDL4J jar for the benchmark: no appenders, nothing logged, so
     PDDL4J's timings do not include console output and its messages do not clutter the table. -->
<Configuration status="OFF">
  <Appenders/>
  <Loggers>
    <Root level="off"/>
  </Loggers>
</Configuration>
