#!/usr/bin/perl
# Writes a help2man include file (a [SUBCOMMANDS] section) from the --help of
# every subcommand of a CLI11 program, descending into nested subcommands
# (`labels check`, `import hot3d`), so the man page lists what the program
# itself says and a new subcommand appears without anyone editing a list.
#
#   cli-subcommands-man.pl PROGRAM NAME > subcommands.h2m
#
# PROGRAM is the built binary; NAME is what the page calls it. The binary is
# started with argv[0] = NAME because CLI11 prints argv[0] in "Usage:", which
# would otherwise put the build directory into the installed page.
use strict;
use warnings;

my ($program, $name) = @ARGV;
die "usage: $0 PROGRAM NAME\n" unless defined $name;

sub help_of {
  my @words = @_;
  my $pid = open(my $out, '-|') // die "$0: fork: $!\n";
  if ($pid == 0) {  # the child: the block form of exec sets argv[0]
    exec { $program } $name, @words, '--help';
    die "$0: $program: $!\n";
  }
  local $/;
  my $text = <$out>;
  close($out) or die "$0: '$name @words --help' failed\n";
  return $text;
}

sub roff_escape {
  my ($s) = @_;
  $s =~ s/\\/\\e/g;
  $s =~ s/-/\\-/g;
  $s =~ s/^([.'])/\\&$1/;
  return $s;
}

# The names listed under "Subcommands:" in a CLI11 help text.
sub subcommands_in {
  my ($text) = @_;
  my @names;
  my $in = 0;
  for my $line (split /\n/, $text) {
    if ($line =~ /^\S.*:$/) { $in = ($line eq 'Subcommands:'); next; }
    push @names, $1 if $in && $line =~ /^  (\S+)/;
  }
  return @names;
}

# A CLI11 help text as roff: headings in italics, every option or subcommand
# a tagged paragraph (its description may start on the next, indented line).
sub roff_of {
  my ($text) = @_;
  my @out;
  for my $line (split /\n/, $text) {
    next if $line =~ /^\s*$/;
    if ($line =~ /^Usage: (.*)$/) {
      push @out, '.PP', 'Usage: \fB' . roff_escape($1) . '\fR';
    } elsif ($line =~ /^(\S.*):$/) {
      push @out, '.PP', '\fI' . roff_escape($1) . ':\fR';
    } elsif ($line =~ /^  (\S.*?)(?: {2,}(\S.*))?$/) {
      push @out, '.TP', '\fB' . roff_escape($1) . '\fR';
      push @out, roff_escape($2) if defined $2;
    } elsif ($line =~ /^ {3,}(\S.*)$/) {
      push @out, roff_escape($1);
    } else {
      push @out, roff_escape($line);
    }
  }
  return join("\n", @out) . "\n";
}

my @pending = map { [$_] } subcommands_in(help_of());
die "$0: '$name --help' lists no subcommands\n" unless @pending;
print "[SUBCOMMANDS]\n";
print "Each subcommand takes \\fB\\-\\-help\\fR as well; ",
      "what follows is that help, for every subcommand.\n";
while (my $words = shift @pending) {
  my $text = help_of(@$words);
  print '.SS "', roff_escape(join(' ', $name, @$words)), "\"\n";
  print roff_of($text);
  # Nested subcommands come right after their parent, in the parent's order.
  unshift @pending, map { [@$words, $_] } subcommands_in($text);
}
