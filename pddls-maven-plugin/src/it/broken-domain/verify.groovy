def log = new File(basedir, 'build.log').text
// FILE:LINE:COL: error: ... [code], as pddls check prints it, so that IDEs link it.
def line = log.readLines().find { it.contains('domain.pddls:') && it.contains(': error: ') }
assert line != null : 'no FILE:LINE:COL: error line in the log'
assert line =~ /domain\.pddls:\d+:\d+: error: .*insertible.*\[[a-z-]+\]/
assert log.contains('pddls check: 2 files, 1 error')
assert !log.contains('pddls plan: scenario')
return true
