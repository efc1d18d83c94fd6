# expect: 36_two_documents.yaml:3:1: error: a task script is one YAML document; this is a second one ('---')
name: one
---
name: two
