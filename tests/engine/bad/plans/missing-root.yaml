# expect: PL101 2
plan: p
description: no root node
