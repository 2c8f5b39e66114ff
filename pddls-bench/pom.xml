<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>org.pddls</groupId>
    <artifactId>pddls-parent</artifactId>
    <version>0.1.0-SNAPSHOT</version>
  </parent>
  <!-- A module of its own because it compares against PDDL4J, whose jar bundles log4j 2.11.0 with
       JndiLookup: that jar must never reach the product's classpath. Nothing depends on this module.
       The normal build only compiles it; the benchmark runs with -Pbench (see README.md). -->
  <artifactId>pddls-bench</artifactId>
  <name>PDDLS benchmarks</name>

  <properties>
    <!-- Overridable on the command line: -Dbench.args="..." -Dbench.jvm="...". -->
    <bench.args>${pddls.corpus}</bench.args>
    <bench.jvm>-Xms4g -Xmx4g -XX:+UseParallelGC</bench.jvm>
  </properties>

  <dependencies>
    <dependency>
      <groupId>org.pddls</groupId>
      <artifactId>pddls-core</artifactId>
    </dependency>
    <dependency>
      <groupId>com.github.pellierd</groupId>
      <artifactId>pddl4j</artifactId>
      <exclusions>
        <!-- The PDDL4J jar already bundles these (log4j 2.11.0, json-simple); a second copy of log4j in
             another version would mix classes of both on the class path. -->
        <exclusion>
          <groupId>org.apache.logging.log4j</groupId>
          <artifactId>*</artifactId>
        </exclusion>
        <exclusion>
          <groupId>com.googlecode.json-simple</groupId>
          <artifactId>json-simple</artifactId>
        </exclusion>
      </exclusions>
    </dependency>
    <dependency>
      <groupId>org.slf4j</groupId>
      <artifactId>slf4j-simple</artifactId>
      <scope>runtime</scope>
    </dependency>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <profiles>
    <!-- mvn -B -Dpddls.target=target-bench -pl pddls-bench -am -Pbench -DskipTests package
         runs ParserBenchmark in a forked JVM with a fixed heap once the module is packaged. -->
    <profile>
      <id>bench</id>
      <build>
        <plugins>
          <plugin>
            <groupId>org.codehaus.mojo</groupId>
            <artifactId>exec-maven-plugin</artifactId>
            <executions>
              <execution>
                <id>parser-benchmark</id>
                <phase>package</phase>
                <goals><goal>exec</goal></goals>
                <configuration>
                  <executable>java</executable>
                  <commandlineArgs>${bench.jvm} -cp %classpath org.pddls.bench.ParserBenchmark ${bench.args}</commandlineArgs>
                </configuration>
              </execution>
            </executions>
          </plugin>
        </plugins>
      </build>
    </profile>
  </profiles>
</project>
