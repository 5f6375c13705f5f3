# polymake script for tests/polymake_crosscheck.rs; run as
#   polymake --script polymake_check.pl CASES_FILE
#
# CASES_FILE has one case per line:
#   case ID TUTTE N M x0 y0 z0 ... x(N-1) y(N-1) z(N-1) a0 b0 ... a(M-1) b(M-1)
# with exact rational coordinates ("p" or "p/q") and the M undirected edges
# of the input graph on the nodes 0..N-1. TUTTE is 1 when polymake's own
# tutte_lifting should be run on the graph too.
#
# For every case it prints
#   hull ID dim D nv NV fv F0 F1 F2 map J0,J1,.. labels L0,L1,.. edges a-b ... facets a,b,c|...
# where polymake computed the convex hull of the points [1, x, y, z]; vertex
# i of the hull is input point J_i (found by exact row comparison), L_i is
# its VERTEX_LABEL, and edges / facets are in hull vertex indices.
# When TUTTE is 1 it also prints either
#   tutte ID ok fv F0 F1 F2 hull_dim D hull_nv NV hull_fv F0 F1 F2 map J0,.. edges a-b ... iso 0|1
# (fv: the polytope tutte_lifting returned, whose combinatorics it copies
# from the input; hull_*: the convex hull of its VERTICES recomputed from
# scratch, with map / edges like above relative to those VERTICES, which
# tutte_lifting indexes by graph node; iso: polymake's isomorphism test of
# the recomputed hull graph against the input graph), or
#   tutte ID err MESSAGE
# and finally
#   done COUNT

use application "polytope";

sub exact_row_map {
    my ($vertices, $points) = @_;
    my @map;
    for my $i (0 .. $vertices->rows - 1) {
        my $found = -1;
        for my $j (0 .. $points->rows - 1) {
            if ($vertices->row($i) == $points->row($j)) { $found = $j; last; }
        }
        push @map, $found;
    }
    return join(",", @map);
}

sub edge_list {
    my ($p) = @_;
    return join(" ", map { join("-", @$_) } @{$p->GRAPH->EDGES});
}

sub facet_list {
    my ($p) = @_;
    return join("|", map { join(",", @$_) } @{rows($p->VERTICES_IN_FACETS)});
}

sub one_line {
    my ($s) = @_;
    $s =~ s/\s+/ /g;
    return $s;
}

my ($file) = @ARGV;
open(my $in, "<", $file) or die "cannot open $file: $!";
my $count = 0;
while (my $line = <$in>) {
    chomp $line;
    next if $line eq "";
    my @t = split(/ /, $line);
    die "bad case line: $line" unless $t[0] eq "case";
    my ($id, $tutte, $n, $m) = @t[1 .. 4];
    my @coords = @t[5 .. 4 + 3 * $n];
    my @ends = @t[5 + 3 * $n .. 4 + 3 * $n + 2 * $m];
    die "case $id: expected " . (3 * $n + 2 * $m) . " numbers" unless scalar(@t) == 5 + 3 * $n + 2 * $m;

    my @rows = map { [1, map { new Rational($_) } @coords[3 * $_ .. 3 * $_ + 2]] } 0 .. $n - 1;
    my $points = new Matrix<Rational>(\@rows);
    my $p = new Polytope<Rational>(POINTS => $points, POINT_LABELS => [map { "$_" } 0 .. $n - 1]);
    print "hull $id dim ", $p->DIM, " nv ", $p->N_VERTICES, " fv ", $p->F_VECTOR,
        " map ", exact_row_map($p->VERTICES, $points),
        " labels ", join(",", @{$p->VERTEX_LABELS}),
        " edges ", edge_list($p), " facets ", facet_list($p), "\n";

    if ($tutte) {
        my $adj = new GraphAdjacency<Undirected>($n);
        for my $k (0 .. $m - 1) { $adj->edge($ends[2 * $k], $ends[2 * $k + 1]); }
        my $lifted = eval { tutte_lifting(new graph::Graph(ADJACENCY => $adj)) };
        if (!defined($lifted)) {
            print "tutte $id err ", one_line($@), "\n";
        } else {
            my $v = $lifted->VERTICES;
            my $q = new Polytope<Rational>(POINTS => $v);
            my $iso = graph::isomorphic($adj, $q->GRAPH->ADJACENCY) ? 1 : 0;
            print "tutte $id ok fv ", $lifted->F_VECTOR,
                " hull_dim ", $q->DIM, " hull_nv ", $q->N_VERTICES, " hull_fv ", $q->F_VECTOR,
                " map ", exact_row_map($q->VERTICES, $v),
                " edges ", edge_list($q), " iso $iso\n";
        }
    }
    $count++;
}
print "done $count\n";
